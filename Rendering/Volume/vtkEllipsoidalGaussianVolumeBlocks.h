/**
 * @class   vtkEllipsoidalGaussianVolumeBlocks
 * @brief   block grid of feature bounding boxes for empty-space skipping
 *
 * Private helper of vtkEllipsoidalGaussianVolumeMapper (not wrapped). The
 * volume is cut into blocks of B^3 voxel cells (B = 8, doubled until there are
 * at most 32768 blocks). Each block keeps the bounding box, in feature space,
 * of every feature a trilinear sample inside it can take: the value range and
 * a gradient-magnitude range over the block's voxels padded by one voxel on
 * each side. The gradient at a sample is the trilinear interpolation of the
 * voxel-centre central differences (clamped indices), so its magnitude lies
 * between the distance from the origin to the box of the voxel gradient
 * components and the largest voxel gradient magnitude.
 *
 * Non-finite values (NaN, Inf) take no part in the boxes: the shader treats a
 * sample that reads one as transparent, and a voxel gradient whose stencil
 * holds one is left out too. The pass that builds the boxes also counts them
 * (GetNumberOfNonFiniteValues), so that count costs no second pass. A block
 * with no finite feature at all is never active.
 *
 * Skipping charges each ray exactly (see etfShadingImpl.glsl): the pass that
 * follows an ETF change gives each block its extinction bound
 * kappa_b = sum_j tau_j max_{box} g_j (per world unit; g_j the ETF's Gaussian,
 * its box maximum from etf::MaximumGaussianOverBox of Core/BoxBound.h), an
 * upper bound of the extinction at every sample and along every segment
 * inside the block. A ray leaps over the samples or segments inside a block
 * only while the optical depth it has skipped so far plus kappa_b times the
 * length it leaps stays within the per-ray budget (1/256): no ray ever loses
 * more than the budget, wherever the budget goes. A block with kappa_b = 0 is
 * always leapt. GetExtinctionTexels() holds the bounds for the shader.
 *
 * With lists on (the lists argument of ComputeActiveFlags; off, the pass
 * builds none and HasLists() is false), the same pass gives each block its
 * list of ETFs (a mask of 64 bits, two
 * words): the ETFs with the smallest bounds tau_j diag max_{box} g_j (diag
 * the block's world diagonal, the longest chord through it) are dropped from
 * it while the sum of the dropped bounds stays at or below the list depth
 * given to ComputeActiveFlags. The extinction the list drops (per world
 * unit) is the second component of the block's extinction texel: a ray uses
 * the list only when that, times the length it evaluates with the list, also
 * fits in what is left of its budget (and all ETFs otherwise), so lists keep
 * the same per-ray guarantee.
 */
#ifndef vtkEllipsoidalGaussianVolumeBlocks_h
#define vtkEllipsoidalGaussianVolumeBlocks_h

#include "vtkType.h" // For vtkMTimeType

#include <cstddef> // For size_t
#include <vector>  // For std::vector

class vtkDataArray;
class vtkImageData;

class vtkEllipsoidalGaussianVolumeBlocks
{
public:
  struct Gaussian
  {
    double Center[2];
    double Whitening[4]; // row-major, W^T W = Sigma^-1
    double Tau;          // extinction per world unit at the centre
  };

  /**
   * Rebuild the boxes if the input, its scalars, the mode or the components
   * changed; returns true when rebuilt. components[a] is the scalar component
   * of feature axis a (axis 1 is read only when twoFields).
   */
  bool Update(vtkImageData* input, vtkDataArray* scalars, bool twoFields, const int components[2]);

  /**
   * Set the blocks' extinction bounds and ETF lists for these Gaussians.
   * rayDepth is the per-ray budget (a block is counted active when kappa_b
   * diag exceeds it); listDepth the most bound (tau_j diag max g_j summed)
   * a list may drop. The lists (a sort per block) are built only when
   * lists; without them HasLists() is false and each block's dropped
   * extinction is 0.
   */
  void ComputeActiveFlags(
    const std::vector<Gaussian>& gaussians, double rayDepth, double listDepth, bool lists);

  /** The most Gaussians a list holds (two 32-bit words). */
  static constexpr int MaximumListFunctions = 64;
  /** Whether the last ComputeActiveFlags built the lists. */
  bool HasLists() const { return this->ListsBuilt; }
  /** Word w (0: Gaussians 0-31, 1: 32-63) of the block's list: bit j set = Gaussian 32 w + j kept (HasLists() only). */
  unsigned int GetListWord(int block, int word) const
  {
    return this->Lists[2 * static_cast<std::size_t>(block) + word];
  }
  /** Entries kept in all lists (the ETF evaluations per sample, summed over blocks). */
  vtkIdType GetNumberOfListEntries() const { return this->ListEntries; }
  /** The lists, two words per block, x fastest: as the bytes of an RGBA8
   * texture of (2 nx, ny, nz) texels, texel (2 i + w, j, k) is word w of
   * block (i, j, k), its least significant byte in R on a little-endian host. */
  const std::vector<unsigned int>& GetLists() const { return this->Lists; }

  int GetBlockSize() const { return this->BlockSize; }
  void GetBlockCounts(int counts[3]) const;
  int* GetBlockCounts() { return this->Counts; }
  /** Values of the components read that are NaN or infinite (counted by the last rebuild). */
  vtkIdType GetNumberOfNonFiniteValues() const { return this->NonFiniteValues; }
  /** Values read by the last rebuild (voxels times components read). */
  vtkIdType GetNumberOfValues() const { return this->Values; }
  int GetNumberOfBlocks() const;
  /** Blocks with kappa_b diag above the per-ray budget: no ray leaps one whole along its diagonal. */
  int GetNumberOfActiveBlocks() const { return this->ActiveBlocks; }
  /** Blocks with kappa_b = 0 (no drawn ETF reaches them, or no finite feature): always leapt. */
  int GetNumberOfEmptyBlocks() const { return this->EmptyBlocks; }
  /** kappa_b (world units^-1) of a block, all drawn ETFs. */
  float GetExtinction(int block) const { return this->ExtinctionTexels[2 * static_cast<std::size_t>(block)]; }
  /** Two floats per block, x fastest: kappa_b and the extinction its list drops (an RG32F texture of nx x ny x nz). */
  const std::vector<float>& GetExtinctionTexels() const { return this->ExtinctionTexels; }
  /** Feature box of a block: (min0, max0, min1, max1). */
  const float* GetBox(int block) const { return &this->Boxes[4 * block]; }

private:
  void ComputeBoxes(vtkImageData* input, vtkDataArray* scalars, bool twoFields);
  std::vector<char> Empty; // 1: the block has no finite feature

  vtkDataArray* BuiltScalars = nullptr;
  vtkMTimeType BuiltScalarsMTime = 0;
  vtkMTimeType BuiltInputMTime = 0;
  bool BuiltTwoFields = false;
  int BuiltComponents[2] = { -1, -1 };
  vtkIdType NonFiniteValues = 0;
  vtkIdType Values = 0;
  int BlockSize = 8;
  int Counts[3] = { 0, 0, 0 };
  double BlockDiagonal = 0.0;
  int ActiveBlocks = 0;
  int EmptyBlocks = 0;
  std::vector<float> Boxes;
  std::vector<float> ExtinctionTexels;
  std::vector<unsigned int> Lists;
  vtkIdType ListEntries = 0;
  bool ListsBuilt = false;
};

#endif
