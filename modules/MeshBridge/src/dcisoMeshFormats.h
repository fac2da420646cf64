#ifndef dcisoMeshFormats_h
#define dcisoMeshFormats_h

// The polygon formats the bridge writes and reads itself, at full double precision: VTK 9.1's
// PLY writer stores float, and its OBJ and PLY readers return float points, which would round
// the coordinates the Delaunay triangulation was built on (and can break facets).

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace dciso::formats
{
/** OFF with 17 significant digits. */
void WriteOff(vtkPolyData * poly, const std::string & path);
vtkSmartPointer<vtkPolyData> ReadOff(const std::string & path);

/** Wavefront OBJ: `v x y z` with 17 significant digits and `f a b c` (1-based). */
void WriteObj(vtkPolyData * poly, const std::string & path);
/** Reads `v` and `f` lines (f entries may be `i`, `i/t`, `i//n` or `i/t/n`; negative ids count from
 * the end); other lines are skipped. */
vtkSmartPointer<vtkPolyData> ReadObj(const std::string & path);

/** Binary little-endian PLY: double x, y, z (and the first point-data array as a double property
 * named after it), faces as `list uchar int vertex_indices`. */
void WritePly(vtkPolyData * poly, const std::string & path);
/** ASCII and binary (either endianness) PLY with any numeric property types; vertex x, y, z and
 * the face list `vertex_indices` (or `vertex_index`) are read, other elements and properties
 * skipped. Coordinates keep the precision of the file (double stays double). */
vtkSmartPointer<vtkPolyData> ReadPly(const std::string & path);
} // namespace dciso::formats

#endif
