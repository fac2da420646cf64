// extract-surface IMAGE LEVEL MESH: the Delaunay-conforming iso-surface of IMAGE at LEVEL, written
// to MESH (.vtp, .vtk, .ply, .obj, .off, .stl), with its counts on stdout.
#include "dcisoImageIO.h"
#include "dcisoMeshBridge.h"
#include "itkDelaunayConformingIsoSurfaceFilter.h"

#include <cstdlib>
#include <exception>
#include <iostream>

int main(int argc, char * argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: extract-surface IMAGE LEVEL MESH\n";
    return 2;
  }
  try
  {
    using ImageType = itk::Image<float, 3>;
    const ImageType::Pointer image = dciso::ReadScalarImage<float>(argv[1]);
    auto filter = itk::DelaunayConformingIsoSurfaceFilter<ImageType>::New();
    filter->SetInput(image);
    filter->SetLevel(std::atof(argv[2]));
    filter->SetConnectednessPair(dciso::ConnectednessPair::Pair6_18);
    filter->Update();
    dciso::WriteMesh(filter->GetOutput(), argv[3]);
    std::cout << filter->GetOutput()->GetNumberOfPoints() << " vertices, " << filter->GetOutput()->GetNumberOfCells()
              << " triangles, " << filter->GetNumberOfDelaunayFacets() << " Delaunay facets\n";
    return 0;
  }
  catch (const std::exception & e)
  {
    std::cerr << "extract-surface: " << e.what() << "\n";
    return 1;
  }
}
