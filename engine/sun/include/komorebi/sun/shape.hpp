#pragma once
// The sun's shape: what the sky looks like around the sun's centre, as relative radiance
// over the 2 alpha square, and its rasterization into the normalised kernel the
// sun-kernel pass convolves with.
//
// Offsets (dr, du) are tangent-plane coordinates at unit distance along L in the observer
// frame (R right, U up, see frame.hpp); they equal radians to within alpha^2 / 3 ~ 1e-5
// relative, and make the kernel radius exactly t * tan(alpha) (docs/design.md#kernel-radius).

#include <optional>
#include <string>
#include <vector>

namespace kmr::sun {

/// Which model the shape follows.
enum class ShapeKind {
    Disk,         ///< uniform disk (limb_u ignored)
    LimbDarkened, ///< I(mu)/I(1) = 1 - u (1 - mu), mu = sqrt(1 - (rho/R)^2)
    Eclipse,      ///< (limb-darkened if limb_u > 0) disk minus a moon disk
    Image,        ///< a square image covering the 2 alpha square
};

/// A sun image's pixels: a square of linear luminance over the 2 alpha square, row 0 = top
/// (zenith side), row-major. The host decodes its file (our apps: komorebi/harness/sun_image_file.hpp).
struct SunImage {
    int size = 0;                 ///< pixels per side
    std::vector<float> luminance; ///< size * size values, finite and >= 0, not all 0
};

/// User-facing description of the sun's shape; Shape::create validates it.
struct ShapeDesc {
    ShapeKind kind = ShapeKind::Disk;
    double radius_deg = 0.2666;            ///< angular radius alpha, (0, 10] degrees; images cover 2 alpha
    double limb_u = 0.0;                   ///< limb darkening coefficient, [0, 1]
    double moon_dx_deg = 0.0;              ///< moon centre offset toward the observer's right
    double moon_dy_deg = 0.0;              ///< moon centre offset toward the zenith side
    std::optional<double> moon_radius_deg; ///< (0, 10] degrees; default = radius_deg
    SunImage image;                        ///< Image: its pixels
};

/// A rasterized, normalised kernel: an n x n grid over a square centred on the sun.
/// Row 0 is the top (+U, zenith side); the column index grows toward +R. Each cell holds
/// the cell-averaged radiance divided by the total, so the weights sum to 1 (all zero
/// when the sun is fully eclipsed).
struct KernelImage {
    int n = 0;                  ///< cells per side
    double cell = 0.0;          ///< cell side in tangent units
    std::vector<double> values; ///< n*n normalised weights in double, row-major
    std::vector<float> weights; ///< the same as float for upload; residual folded into the peak
    double weight_sum = 0.0;    ///< sum of `weights` in double (divide by it for V = 1 exactly)

    /// Double weight at (row, col).
    double at(int row, int col) const { return values[static_cast<size_t>(row) * n + col]; }
    /// Right offset dr of the centre of column `col` (grows toward +R).
    double cell_dr(int col) const { return (col + 0.5 - 0.5 * n) * cell; }
    /// Up offset du of the centre of row `row` (row 0 is the +U side).
    double cell_du(int row) const { return (0.5 * n - row - 0.5) * cell; }
};

/// A validated sun shape. Cheap to copy (an image shape holds its pixels, typically 64^2).
class Shape {
  public:
    /// Validates `desc` and builds the shape. Throws kmr::InputError naming the parameter
    /// and its allowed range for NaN/Inf, radius_deg or moon_radius_deg outside (0, 10],
    /// limb_u outside [0, 1], and an image that is empty, not size x size, larger than
    /// 4096 x 4096, holds negative or non-finite values, or is all black.
    static Shape create(const ShapeDesc& desc);

    /// A uniform disk of angular radius radius_deg.
    static Shape disk(double radius_deg = 0.2666);

    ShapeKind kind() const { return desc_.kind; }
    const ShapeDesc& desc() const { return desc_; }
    /// tan(alpha): the shape's support is the square [-h, h]^2.
    double half_extent() const { return half_; }

    /// Relative radiance at offset (dr, du) (tangent units); 0 outside the shape. Disk
    /// centre = 1 for the disk kinds; the pixel value (nearest) for images.
    double radiance(double dr, double du) const;

    /// True when radiance only takes the values 0 and 1 (disk and eclipse without limb
    /// darkening); such shapes decompose exactly into row spans.
    bool binary() const;

    /// Rasterizes the 2 alpha square into n x n cells, each the mean of s x s samples
    /// (anti-aliased area coverage for disk edges). Throws InputError for n < 1, s < 1.
    KernelImage rasterize(int n, int supersample = 8) const;

    /// Rasterizes for a kernel of radius r texels (the sun's radius t tan(alpha) divided by
    /// the texel size): (2R+1)^2 texels, R = max(0, ceil(r - 1/2)), texel = tan(alpha) / r,
    /// centred on the sun. Throws InputError when r is not finite or < 0.
    KernelImage rasterize_texels(double radius_texels, int supersample = 8) const;

    /// Radiance-weighted visible share of the uneclipsed sun: the eclipse's irradiance
    /// dimming factor (the area share for a uniform disk). 1 for the other kinds.
    double visible_fraction() const { return visible_fraction_; }

    /// True when the moon hides the whole sun: the total weight is zero and V = 0.
    bool fully_eclipsed() const { return fully_eclipsed_; }

    /// Empty, or a message for the user (e.g. full eclipse).
    const std::string& warning() const { return warning_; }

  private:
    Shape() = default;
    KernelImage rasterize_region(int n, double cell, int supersample) const;
    double disk_radiance(double dr, double du) const;

    ShapeDesc desc_;
    double half_ = 0.0;   // tan(alpha)
    double moon_x_ = 0.0; // moon centre and radius, tangent units
    double moon_y_ = 0.0;
    double moon_r_ = 0.0;
    int image_size_ = 0;
    std::vector<float> image_; // luminance, row 0 = top
    double visible_fraction_ = 1.0;
    bool fully_eclipsed_ = false;
    std::string warning_;
};

} // namespace kmr::sun
