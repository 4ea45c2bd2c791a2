#include "sph/geometry/StlShape.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <vtkImplicitPolyDataDistance.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <stdexcept>

namespace sph {

struct StlShape::Impl {
    vtkSmartPointer<vtkPolyData> surface;
    vtkNew<vtkImplicitPolyDataDistance> distance;
};

StlShape::StlShape(const std::string& path, Real dp) : impl_(std::make_unique<Impl>()), eps_(latticeTolerance(dp)) {
    if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("cannot open STL file '" + path + "'");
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
