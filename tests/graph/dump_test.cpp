// to_text and to_dot. The DOT output is parsed back and its structure checked: a digraph
// whose edges join declared pass and resource nodes, with culled passes greyed.

#include "graph_test_util.hpp"

#include <cctype>
#include <map>
#include <set>

using namespace kmr::graph;
using namespace kmr::graph::test;

namespace {

struct Dot {
    std::string kind, name;
    std::map<std::string, std::map<std::string, std::string>> nodes;
    struct Edge {
        std::string from, to;
        std::map<std::string, std::string> attrs;
    };
    std::vector<Edge> edges;
};

// A small parser for the DOT subset to_dot writes: statements `id [attrs];`,
// `a -> b [attrs];`, and `node|edge|graph [attrs];` / `key=value;` defaults.
class DotParser {
  public:
    explicit DotParser(const std::string& text) : s_(text) {}

    Dot parse() {
        Dot dot;
        dot.kind = ident();
        dot.name = id();
        expect('{');
        while (peek() != '}') {
            std::string first = id();
            if (peek() == '=') { // graph attribute
                ++i_;
                (void)id();
                expect(';');
                continue;
            }
            if (peek() == '-') {
                expect('-');
                expect('>');
                Dot::Edge e{first, id(), {}};
                if (peek() == '[') e.attrs = attrs();
                dot.edges.push_back(e);
            } else {
                auto a = peek() == '[' ? attrs() : std::map<std::string, std::string>{};
                if (first != "node" && first != "edge" && first != "graph") {
                    if (dot.nodes.count(first)) throw std::runtime_error("node declared twice: " + first);
                    dot.nodes[first] = a;
                }
            }
            expect(';');
        }
        expect('}');
        skip();
        if (i_ != s_.size()) throw std::runtime_error("trailing text after the graph");
        return dot;
    }

  private:
    void skip() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_])))
            ++i_;
    }
    char peek() {
        skip();
        if (i_ >= s_.size()) throw std::runtime_error("unexpected end");
        return s_[i_];
    }
    void expect(char c) {
        if (peek() != c) throw std::runtime_error(std::string("expected '") + c + "' at " + std::to_string(i_));
        ++i_;
    }
    std::string ident() {
        skip();
        size_t start = i_;
        while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
            ++i_;
        if (start == i_) throw std::runtime_error("expected an identifier at " + std::to_string(i_));
        return s_.substr(start, i_ - start);
    }
    std::string id() {
        if (peek() != '"') return ident();
        ++i_;
        std::string out;
        while (i_ < s_.size() && s_[i_] != '"') {
            if (s_[i_] == '\\' && i_ + 1 < s_.size()) {
                out += s_[i_];
                ++i_;
            }
            out += s_[i_++];
        }
        expect('"');
        return out;
    }
    std::map<std::string, std::string> attrs() {
        std::map<std::string, std::string> out;
        expect('[');
        while (peek() != ']') {
            std::string key = ident();
            expect('=');
            out[key] = id();
            if (peek() == ',') ++i_;
        }
        expect(']');
        return out;
    }

    std::string s_;
    size_t i_ = 0;
};

} // namespace

TEST(GraphDump, TextListsOrderBarriersCulledAndResources) {
    CompiledGraph c = small_frame();
    std::string text = to_text(c);
    SCOPED_TRACE(text);
    EXPECT_NE(text.find("graph: 5 passes (4 run, 1 culled)"), std::string::npos);
    EXPECT_NE(text.find("[0] sun (graphics)"), std::string::npos);
    EXPECT_NE(text.find("[3] light (graphics)"), std::string::npos);
    EXPECT_NE(text.find("barrier image 'visibility' COMPUTE_SHADER:SHADER_STORAGE_WRITE GENERAL -> "
                        "FRAGMENT_SHADER:SHADER_SAMPLED_READ SHADER_READ_ONLY_OPTIMAL"),
              std::string::npos);
    EXPECT_NE(text.find("final:\n    barrier image 'swap'"), std::string::npos);
    EXPECT_NE(text.find("culled:\n  debug: unused"), std::string::npos);
    EXPECT_NE(text.find("'depth' image 64x64 D32_SFLOAT mips 1 usage SAMPLED|DEPTH_STENCIL_ATTACHMENT, "
                        "transient, passes [0, 1], block 0"),
              std::string::npos);
    EXPECT_NE(text.find("memory: "), std::string::npos);
}

TEST(GraphDump, DotParsesAsADigraphOfPassesAndResources) {
    CompiledGraph c = small_frame();
    std::string text = to_dot(c);
    SCOPED_TRACE(text);
    Dot dot;
    ASSERT_NO_THROW(dot = DotParser(text).parse());
    EXPECT_EQ(dot.kind, "digraph");

    size_t pass_nodes = 0;
    for (const auto& [id, attrs] : dot.nodes) {
        if (id[0] == 'p') {
            ++pass_nodes;
            EXPECT_EQ(attrs.at("shape"), "box");
        } else {
            EXPECT_EQ(id[0], 'r');
            EXPECT_EQ(attrs.at("shape"), "ellipse");
        }
    }
    EXPECT_EQ(pass_nodes, c.passes.size());

    // Culled passes are grey; passes that run are not.
    const std::string debug = "p" + std::to_string(c.find_pass("debug"));
    EXPECT_EQ(dot.nodes.at(debug).at("fillcolor"), "#dddddd");
    EXPECT_NE(dot.nodes.at(debug).at("label").find("culled"), std::string::npos);
    EXPECT_NE(dot.nodes.at("p" + std::to_string(c.find_pass("sun"))).at("fillcolor"), "#dddddd");

    // Every edge joins a pass and a resource, both declared; every access is an edge.
    std::set<std::string> labels;
    size_t access_edges = 0;
    for (const Dot::Edge& e : dot.edges) {
        ASSERT_TRUE(dot.nodes.count(e.from)) << e.from;
        ASSERT_TRUE(dot.nodes.count(e.to)) << e.to;
        EXPECT_NE(e.from[0], e.to[0]) << e.from << " -> " << e.to;
        labels.insert(e.attrs.at("label"));
        if (e.attrs.at("label") != "keeps") ++access_edges;
    }
    size_t accesses = 0;
    for (const CompiledPass& p : c.passes)
        accesses += p.accesses.size();
    EXPECT_EQ(access_edges, accesses);
    EXPECT_TRUE(labels.count("depth_output"));
    EXPECT_TRUE(labels.count("sample(compute)"));
    EXPECT_TRUE(labels.count("write_storage(compute)"));
    EXPECT_TRUE(labels.count("keeps")); // refine keeps what kernel wrote

    // The presented version is marked as an output.
    const uint32_t swap = c.find_resource("swap");
    EXPECT_EQ(dot.nodes.at("r" + std::to_string(swap) + "_v1").at("peripheries"), "2");
}
