// Surface meshes (common/mesh/surface_mesh.h): a ball of probability comes out as a closed
// surface of the ball's area and volume in world millimetres, wound outwards whatever the
// matrix's handedness, as binary STL and as OBJ; wrong extensions and empty surfaces refused.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>

#include "common/mesh/surface_mesh.h"
#include "scratch_dir.h"

namespace volpaint {
namespace {

using Triangle = std::array<std::array<double, 3>, 3>;
constexpr int kN = 40;
constexpr double kRadius = 12;  // voxels

// A smooth ball: probability 1 inside radius 12 voxels of the centre, falling to 0 over 2 voxels.
std::vector<float> ball() {
    std::vector<float> p(std::size_t(kN) * kN * kN);
    std::size_t i = 0;
    for (int z = 0; z < kN; ++z)
        for (int y = 0; y < kN; ++y)
            for (int x = 0; x < kN; ++x, ++i) {
                const double r = std::hypot(x - 19.5, y - 19.5, z - 19.5);
                p[i] = float(std::clamp(0.5 - (r - kRadius) / 2.0, 0.0, 1.0));
            }
    return p;
}

std::vector<Triangle> read_binary_stl(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char header[80];
    std::uint32_t count = 0;
    in.read(header, 80);
    in.read(reinterpret_cast<char*>(&count), 4);
    std::vector<Triangle> out(count);
    for (Triangle& t : out) {
        float f[12];
        std::uint16_t attribute = 0;
        in.read(reinterpret_cast<char*>(f), sizeof f);
        in.read(reinterpret_cast<char*>(&attribute), 2);
        for (int v = 0; v < 3; ++v)
            for (int c = 0; c < 3; ++c) t[v][c] = f[3 + 3 * v + c];
    }
    EXPECT_TRUE(in) << path << " is shorter than its triangle count says";
    return out;
}

double area(const std::vector<Triangle>& ts) {
    double a = 0;
    for (const Triangle& t : ts) {
        const std::array<double, 3> u{t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]};
        const std::array<double, 3> w{t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]};
        a += 0.5 * std::hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                              u[0] * w[1] - u[1] * w[0]);
    }
    return a;
}

// Signed volume by the divergence theorem: positive when the triangles wind outwards.
double signed_volume(const std::vector<Triangle>& ts) {
    double v = 0;
    for (const Triangle& t : ts)
        v += (t[0][0] * (t[1][1] * t[2][2] - t[1][2] * t[2][1]) -
              t[0][1] * (t[1][0] * t[2][2] - t[1][2] * t[2][0]) +
              t[0][2] * (t[1][0] * t[2][1] - t[1][1] * t[2][0])) /
             6.0;
    return v;
}

Affine scaled(double sx, double sy, double sz) {
    return {{{sx, 0, 0, 0}, {0, sy, 0, 0}, {0, 0, sz, 0}}};
}

TEST(SurfaceMesh, ABallHasItsAreaAndVolumeInMillimetres) {
    const auto dir = testing::scratch_dir();
    const std::string path = (dir / "ball.stl").string();
    const MeshSummary s = write_surface_mesh(path, ball(), Dims{kN, kN, kN}, scaled(2, 2, 2));
    const auto triangles = read_binary_stl(path);
    ASSERT_EQ(std::int64_t(triangles.size()), s.triangles);
    const double r = 2 * kRadius;  // mm
    EXPECT_NEAR(area(triangles), 4 * std::numbers::pi * r * r, 0.05 * 4 * std::numbers::pi * r * r);
    EXPECT_NEAR(signed_volume(triangles), 4.0 / 3.0 * std::numbers::pi * r * r * r,
                0.06 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
    EXPECT_NEAR(s.bounds[1] - s.bounds[0], 2 * r, 2.0);
}

TEST(SurfaceMesh, AMirroredMatrixStillWindsOutwards) {
    const auto dir = testing::scratch_dir();
    const std::string path = (dir / "las.stl").string();
    write_surface_mesh(path, ball(), Dims{kN, kN, kN}, scaled(-1, 1, 1));  // LAS: x flipped
    EXPECT_GT(signed_volume(read_binary_stl(path)), 0.0);
}

TEST(SurfaceMesh, ObjHoldsTheSameSurface) {
    const auto dir = testing::scratch_dir();
    const std::string path = (dir / "ball.obj").string();
    const MeshSummary s = write_surface_mesh(path, ball(), Dims{kN, kN, kN}, scaled(1, 1, 1));
    std::ifstream in(path);
    std::string line;
    std::int64_t vertices = 0, faces = 0;
    while (std::getline(in, line)) {
        vertices += line.rfind("v ", 0) == 0;
        faces += line.rfind("f ", 0) == 0;
    }
    EXPECT_EQ(vertices, s.points);
    EXPECT_EQ(faces, s.triangles);
}

TEST(SurfaceMesh, RefusesOtherExtensionsAndEmptySurfaces) {
    const auto dir = testing::scratch_dir();
    EXPECT_THROW(
        write_surface_mesh((dir / "ball.ply").string(), ball(), Dims{kN, kN, kN}, scaled(1, 1, 1)),
        std::invalid_argument);
    const std::vector<float> nothing(std::size_t(kN) * kN * kN, 0.0f);
    EXPECT_THROW(
        write_surface_mesh((dir / "none.stl").string(), nothing, Dims{kN, kN, kN}, scaled(1, 1, 1)),
        std::runtime_error);
}

}  // namespace
}  // namespace volpaint
