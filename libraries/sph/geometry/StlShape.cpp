#include "sph/geometry/StlShape.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <vtkImplicitPolyDataDistance.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace sph {

struct StlShape::Impl {
    vtkSmartPointer<vtkPolyData> surface;
    vtkNew<vtkImplicitPolyDataDistance> distance;
};

namespace {

// A binary STL is an 80-byte header, a triangle count N and 50 bytes per
// triangle. VTK's reader trusts N: a corrupt count (the fuzzer's first find,
// 538,976,288 in a 736-byte file) made it allocate gigabytes. A file that is
// not plain text, or does not start with "solid", is binary and must hold
// exactly its N triangles.
void checkStlFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open STL file '" + path + "'");
    std::string head(256, '\0');
    in.read(&head[0], static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    const auto size = std::filesystem::file_size(path);
    const auto start = head.find_first_not_of(" \t\r\n");
    const bool solid = start != std::string::npos && head.compare(start, 5, "solid") == 0;
    const bool text = std::all_of(head.begin(), head.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u == '\t' || u == '\n' || u == '\r' || (u >= 32 && u < 127);
    });
    if (solid && text) return;  // ascii: its size bounds what it can hold
    if (size < 84) throw std::runtime_error("STL file '" + path + "' is neither ascii (\"solid ...\") nor a binary STL (84 bytes at least)");
    std::uint32_t n = 0;
    in.clear();
    in.seekg(80);
    in.read(reinterpret_cast<char*>(&n), 4);
    if (size != 84 + 50 * std::uint64_t(n))
        throw std::runtime_error("binary STL file '" + path + "' is truncated or corrupt: its header counts " + std::to_string(n) +
                                 " triangles (" + std::to_string(84 + 50 * std::uint64_t(n)) + " bytes), the file has " +
                                 std::to_string(size) + " bytes");
}

}  // namespace

StlShape::StlShape(const std::string& path, Real dp) : impl_(std::make_unique<Impl>()), eps_(latticeTolerance(dp)) {
    if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("cannot open STL file '" + path + "'");
    checkStlFile(path);
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    impl_->surface = reader->GetOutput();
    triangles_ = static_cast<std::size_t>(impl_->surface->GetNumberOfCells());
    if (triangles_ == 0) throw std::runtime_error("STL file '" + path + "' holds no triangles (not an STL file?)");
    impl_->distance->SetInput(impl_->surface);
    double b[6];
    impl_->surface->GetBounds(b);
    for (int d = 0; d < 3; ++d) { box_.lo[d] = b[2 * d] - dp; box_.hi[d] = b[2 * d + 1] + dp; }
    // A point well outside must be outside: otherwise the triangles face inwards.
    const Vec<3> far = box_.lo - (box_.hi - box_.lo);
    if (signedDistance(far) < 0)
        throw std::runtime_error("STL file '" + path + "': the triangles face inwards (inside and outside would be "
                                 "swapped); flip the surface normals");
}

StlShape::~StlShape() = default;

Real StlShape::signedDistance(const Vec<3>& x) const {
    double p[3] = {x[0], x[1], x[2]};
    return impl_->distance->EvaluateFunction(p);
}

bool StlShape::inside(const Vec<3>& x) const { return signedDistance(x) < -eps_; }

bool StlShape::inWall(const Vec<3>& x, Real t) const {
    const Real s = signedDistance(x);
    return s < -eps_ && -s < t - eps_;
}

template <int D>
std::unique_ptr<Shape<D>> readStlShape(const Dictionary& r, Real dp, const std::string& caseDir) {
    if constexpr (D == 2) {
        (void)dp; (void)caseDir;
        r.fail("shape", "shape stl needs a 3D case (dimension 3); in 2D use box or cylinder");
    } else {
        std::filesystem::path file = r.get<std::string>("file");
        if (file.is_relative()) file = std::filesystem::path(caseDir) / file;
        try {
            return std::make_unique<StlShape>(file.string(), dp);
        } catch (const std::runtime_error& e) {
            r.fail("file", e.what());
        }
    }
}

template std::unique_ptr<Shape<2>> readStlShape<2>(const Dictionary&, Real, const std::string&);
template std::unique_ptr<Shape<3>> readStlShape<3>(const Dictionary&, Real, const std::string&);

namespace {
template <int D>
std::unique_ptr<Shape<D>> stlReader(const Dictionary& r, Real dp, bool, const std::string& caseDir) {
    r.checkKeys(regionKeysWith({"file"}));
    return readStlShape<D>(r, dp, caseDir);
}
const bool registered = ShapeSelection<2>::add("stl", stlReader<2>) && ShapeSelection<3>::add("stl", stlReader<3>);
}  // namespace

}  // namespace sph
