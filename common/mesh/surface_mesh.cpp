#include "common/mesh/surface_mesh.h"

#include <stdexcept>

#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>

namespace volpaint {

namespace {
// The probabilities as VTK image data in voxel-index space (origin 0, spacing 1): the world
// matrix, rotation and flips included, is applied to the mesh afterwards.
vtkSmartPointer<vtkImageData> image_of(std::span<const float> p, const Dims& d) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(int(d.x), int(d.y), int(d.z));
    vtkNew<vtkFloatArray> values;
    values->SetNumberOfComponents(1);
    values->SetNumberOfTuples(vtkIdType(p.size()));
    std::copy(p.begin(), p.end(), values->GetPointer(0));  // x fastest, as VTK orders points
    image->GetPointData()->SetScalars(values);
    return image;
}

vtkSmartPointer<vtkTransform> world_transform(const Affine& m) {
    vtkNew<vtkMatrix4x4> matrix;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 4; ++col) matrix->SetElement(row, col, m[row][col]);
    auto t = vtkSmartPointer<vtkTransform>::New();
    t->SetMatrix(matrix);
    return t;
}

void write(const std::string& path, vtkPolyData* mesh) {
    int ok = 0;
    if (path.ends_with(".stl")) {
        vtkNew<vtkSTLWriter> w;
        w->SetFileName(path.c_str());
        w->SetFileTypeToBinary();
        w->SetInputData(mesh);
        ok = w->Write();
    } else {
        vtkNew<vtkOBJWriter> w;
        w->SetFileName(path.c_str());
        w->SetInputData(mesh);
        ok = w->Write();
    }
    if (!ok) throw std::runtime_error(path + ": cannot write the mesh");
}
}  // namespace

MeshSummary write_surface_mesh(const std::string& path, std::span<const float> probability,
                               const Dims& dims, const Affine& voxel_to_world,
                               const MeshOptions& o) {
    if (!path.ends_with(".stl") && !path.ends_with(".obj"))
        throw std::invalid_argument(path + ": a mesh is written as .stl or .obj");
    if (probability.size() != std::size_t(dims.count()))
        throw std::invalid_argument(path + ": the probabilities do not fit the volume's grid");
    vtkNew<vtkFlyingEdges3D> surface;
    surface->SetInputData(image_of(probability, dims));
    surface->SetValue(0, o.threshold);
    surface->ComputeNormalsOff();  // recomputed once the mesh is in the world
    vtkNew<vtkWindowedSincPolyDataFilter> smooth;
    smooth->SetInputConnection(surface->GetOutputPort());
    smooth->SetNumberOfIterations(o.smoothing_iterations);
    smooth->SetPassBand(0.1);
    smooth->NormalizeCoordinatesOn();  // the pass band then means the same at every size
    smooth->BoundarySmoothingOff();
    vtkNew<vtkTransformPolyDataFilter> to_world;
    to_world->SetInputConnection(o.smoothing_iterations > 0 ? smooth->GetOutputPort()
                                                            : surface->GetOutputPort());
    to_world->SetTransform(world_transform(voxel_to_world));
    // Normals facing out and triangles wound to match, whatever the matrix's handedness (an
    // LAS volume flips the winding a printer's slicer relies on).
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(to_world->GetOutputPort());
    normals->ConsistencyOn();
    normals->AutoOrientNormalsOn();
    normals->SplittingOff();
    normals->Update();
    vtkPolyData* mesh = normals->GetOutput();
    if (mesh->GetNumberOfPolys() == 0)
        throw std::runtime_error(path + ": no surface at probability " +
                                 std::to_string(o.threshold) + " (nothing classified)");
    write(path, mesh);
    MeshSummary s;
    s.points = mesh->GetNumberOfPoints();
    s.triangles = mesh->GetNumberOfPolys();
    mesh->GetBounds(s.bounds.data());
    return s;
}

}  // namespace volpaint
