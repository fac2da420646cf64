#ifndef dcisoMeshBridge_h
#define dcisoMeshBridge_h

#include "dcisoMeshTypes.h"

#include <vtkSmartPointer.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

class vtkPolyData;
class vtkUnstructuredGrid;

namespace dciso
{
/** The mesh type every dciso filter produces: physical double coordinates, double point data. */
using OutputMesh = SurfaceMesh;

/** Converts an itk::Mesh of triangles (and polygons) to vtkPolyData; point data, if any,
 * becomes a double array named `pointDataName`. */
vtkSmartPointer<vtkPolyData> ToPolyData(const OutputMesh * mesh, const std::string & pointDataName = "PointData");

/** Converts an itk::Mesh (triangles, polygons, tetrahedra) to vtkUnstructuredGrid. */
vtkSmartPointer<vtkUnstructuredGrid> ToUnstructuredGrid(const OutputMesh * mesh,
                                                        const std::string & pointDataName = "PointData");

/** Converts vtkPolyData polygons (and a first point-data array, if any) to an itk::Mesh. */
OutputMesh::Pointer FromPolyData(vtkPolyData * polyData);

/** The extensions WriteMesh and ReadMesh accept: .vtp .vtu .vtk .obj .ply .stl .off */
const std::vector<std::string> & SupportedMeshExtensions();

/** Writes the mesh in the format its extension names, atomically (no partial file on failure).
 * Throws std::runtime_error for an unknown extension or a failed write. */
void WriteMesh(const OutputMesh * mesh, const std::string & path, const std::string & pointDataName = "PointData");

/** Writes tetrahedra given as flat vertex ids (four per cell, ids of the points of `points`,
 * whose cells are not read) as .vtu, atomically: the file WriteMesh writes for the same tetrahedra
 * as itk::TetrahedronCell cells, without ITK's cells in memory (about 90 bytes each). Throws
 * std::runtime_error for another extension or a failed write. */
void WriteTetrahedra(const OutputMesh * points,
                     const std::uint32_t * vertices,
                     std::size_t numberOfCells,
                     const std::string & path);

/** Writes triangles given as flat vertex ids (three per triangle, ids of the points of `points`,
 * whose cells are not read) in any format of SupportedMeshExtensions, atomically: the file
 * WriteMesh writes for the same triangles as itk::TriangleCell cells, without ITK's cells in
 * memory (about 80 bytes each). Throws as WriteMesh. */
void WriteTriangles(const OutputMesh * points,
                    const std::uint32_t * vertices,
                    std::size_t numberOfTriangles,
                    const std::string & path);

/** Writes a vtkPolyData (any cells, point and cell data) in the format its extension names, any
 * of SupportedMeshExtensions but .vtu, atomically and with the XML writers' settings of WriteMesh
 * (zlib at level 1). Throws as WriteMesh. */
void WritePolyData(vtkPolyData * poly, const std::string & path);

/** Reads a mesh written by WriteMesh (or any file of those formats). */
OutputMesh::Pointer ReadMesh(const std::string & path);

} // namespace dciso

#endif
