#pragma once
// The error every graph declaration mistake throws: a stale handle, a cycle, a use the
// resource does not allow. Its message names the pass and the resource at fault, e.g.
// "pass 'blur' reads 'hdr' version 1, but pass 'tonemap' wrote version 2 after it".

#include "komorebi/base/error.hpp"

#include <string>
#include <utility>

namespace kmr::graph {

/// A mistake in how passes and resources were declared. Derives from kmr::RuntimeError so a
/// program's top-level handler reports it with exit code 1 instead of crashing.
class GraphError : public kmr::RuntimeError {
  public:
    /// `pass` and `resource` may be empty when the mistake is not about one of them.
    GraphError(const std::string& message, std::string pass = {}, std::string resource = {})
        : kmr::RuntimeError(message), pass_(std::move(pass)), resource_(std::move(resource)) {}

    /// The pass at fault ("" when none).
    const std::string& pass() const { return pass_; }
    /// The resource at fault ("" when none).
    const std::string& resource() const { return resource_; }

  private:
    std::string pass_;
    std::string resource_;
};

} // namespace kmr::graph
