#ifndef dcisoCellBlock_h
#define dcisoCellBlock_h

// Header-only: needs ITK's include path (every module that produces meshes has it).
#include <itkMesh.h>

#include <cstddef>
#include <memory>

namespace dciso
{
/** \brief A mesh's cells container that owns its cells, all of type TCell, in one block.
 *
 * itk::Mesh's usual way, one `new` per cell and one `delete` per cell when the mesh goes, cost
 * more than extracting the surface itself: 160 ns per triangle on the bone phantom at 128^3, most
 * of it in malloc and free (benchmarks/README.md). Here the cells live in one array, freed with the
 * container when its last reference goes, so a mesh that shares the container keeps them alive.
 * The mesh must not delete them one by one: SetCellBlock tells it so. ITK's mesh filters copy cells
 * with MakeCopy, and are not affected. A cell added later with SetCell is the caller's to free. */
template<typename TMesh, typename TCell>
class CellBlockContainer final : public TMesh::CellsContainer
{
public:
  using Pointer = itk::SmartPointer<CellBlockContainer>;

  /** n default cells, element i pointing at cell i. */
  static Pointer New(std::size_t n)
  {
    Pointer container = new CellBlockContainer(n);
    container->UnRegister();
    return container;
  }

  TCell & Cell(std::size_t i) { return m_Block[i]; }

private:
  explicit CellBlockContainer(std::size_t n)
    : m_Block(new TCell[n])
  {
    auto & pointers = this->CastToSTLContainer();
    pointers.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      pointers[i] = &m_Block[i];
    }
  }

  std::unique_ptr<TCell[]> m_Block;
};

/** Hands `cells` to `mesh`, as cells that it must not delete one by one. */
template<typename TMesh, typename TCell>
void SetCellBlock(TMesh * mesh, CellBlockContainer<TMesh, TCell> * cells)
{
  mesh->SetCellsAllocationMethod(itk::MeshEnums::MeshClassCellsAllocationMethod::CellsAllocatedAsStaticArray);
  mesh->SetCells(cells);
}

} // namespace dciso

#endif
