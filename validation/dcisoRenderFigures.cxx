// dciso-render-figures DIR: off-screen renders of real output for the validation report. For the
// grey ellipsoid (48 voxels across) and a bone phantom, side by side: the toolkit's conforming
// surface with its pruned skeleton, and the marching-cubes surface (vtkFlyingEdges3D) with the
// pruned VMTK-style skeleton of its vertices. Writes ellipsoid-skeletons.png and
// bone-skeletons.png. Needs a display: run it under xvfb-run.
#include "dcisoValidationCases.h"
#include "dcisoValidationSkeletons.h"
#include "dcisoVoronoiSkeleton.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPNGWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <iostream>
#include <string>

namespace
{
using namespace dciso::validation;

vtkSmartPointer<vtkPolyData> SurfacePolyData(const SkeletonRun & run)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (std::size_t i = 0; i < run.surfacePoints.size(); i += 3)
  {
    points->InsertNextPoint(&run.surfacePoints[i]);
  }
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  for (std::size_t t = 0; t < run.surfaceTriangles.size(); t += 3)
  {
    const vtkIdType ids[3] = { run.surfaceTriangles[t], run.surfaceTriangles[t + 1], run.surfaceTriangles[t + 2] };
    triangles->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(triangles);
  return poly;
}

vtkSmartPointer<vtkPolyData> SkeletonPolyData(const dciso::VoronoiSkeleton & s)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (std::size_t v = 0; v < s.NumberOfVertices(); ++v)
  {
    points->InsertNextPoint(&s.points[3 * v]);
  }
  auto polygons = vtkSmartPointer<vtkCellArray>::New();
  for (std::size_t f = 0; f < s.NumberOfPolygons(); ++f)
  {
    polygons->InsertNextCell(static_cast<vtkIdType>(s.polygonOffsets[f + 1] - s.polygonOffsets[f]));
    for (std::uint64_t k = s.polygonOffsets[f]; k < s.polygonOffsets[f + 1]; ++k)
    {
      polygons->InsertCellPoint(s.polygonVertices[k]);
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polygons);
  return poly;
}

vtkSmartPointer<vtkActor> Actor(vtkPolyData * poly, const double colour[3], double opacity)
{
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

/** One viewport: the surface, translucent, its pruned skeleton inside, and a caption. */
void AddScene(vtkRenderWindow * window,
              double left,
              const SkeletonRun & run,
              double h,
              const std::string & caption,
              vtkCamera * camera)
{
  const auto pruned = dciso::PruneSkeleton(run.skeleton, dciso::PruningScore::Lambda, dciso::DefaultPruningLambda(h));
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetViewport(left, 0, left + 0.5, 1);
  renderer->SetBackground(1, 1, 1);
  const double surfaceColour[3] = { 0.75, 0.78, 0.85 }, skeletonColour[3] = { 0.8, 0.2, 0.1 };
  renderer->AddActor(Actor(SurfacePolyData(run), surfaceColour, 0.25));
  renderer->AddActor(Actor(SkeletonPolyData(pruned), skeletonColour, 1.0));
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->SetInput((caption + "\npruned skeleton (lambda " + std::to_string(dciso::DefaultPruningLambda(h)).substr(0, 4) +
                  " mm): " + std::to_string(pruned.NumberOfPolygons()) + " polygons, chi " +
                  std::to_string(pruned.EulerCharacteristic()) + " (solid: " + std::to_string(run.surfaceEuler / 2) +
                  ")")
                   .c_str());
  text->GetTextProperty()->SetFontSize(18);
  text->GetTextProperty()->SetColor(0, 0, 0);
  text->SetPosition(10, 10);
  renderer->AddActor2D(text);
  renderer->SetActiveCamera(camera);
  window->AddRenderer(renderer);
}

bool Render(const ValidationCase & c, const std::string & path, double elevation)
{
  const SkeletonRun ours = ToolkitSkeleton(c.image, c.level);
  const SkeletonRun peer = CircumcentreInsideSkeleton(c.image, c.level);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(1600, 800);
  auto camera = vtkSmartPointer<vtkCamera>::New();
  const double h = *std::max_element(c.image->GetSpacing().Begin(), c.image->GetSpacing().End());
  AddScene(window, 0.0, ours, h, "toolkit: conforming surface, inner Delaunay cells", camera);
  AddScene(window, 0.5, peer, h, "marching cubes, circumcentre-inside cells (VMTK-style)", camera);
  window->GetRenderers()->GetFirstRenderer()->ResetCamera();
  camera->Elevation(elevation);
  camera->Azimuth(30);
  camera->Zoom(1.3);
  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->Update();
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  return writer->GetErrorCode() == 0;
}
} // namespace

int main(int argc, char * argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: dciso-render-figures DIR   (under xvfb-run when there is no display)\n";
    return 2;
  }
  const std::string dir = argv[1];
  const auto cases = MakeValidationCases({ 48 });
  const auto find = [&](const std::string & name)
  { return *std::find_if(cases.begin(), cases.end(), [&](const ValidationCase & c) { return c.name == name; }); };
  bool ok = Render(find("grey ellipsoid 48"), dir + "/ellipsoid-skeletons.png", 35);
  for (const auto & c : cases)
  {
    if (c.family == "bone")
    {
      ok = Render(c, dir + "/bone-skeletons.png", 20) && ok;
      break;
    }
  }
  if (!ok)
  {
    std::cerr << "dciso-render-figures: a PNG could not be written in '" << dir << "'\n";
    return 1;
  }
  std::cout << "wrote " << dir << "/ellipsoid-skeletons.png and " << dir << "/bone-skeletons.png\n";
  return 0;
}
