#include "vtkEllipsoidalGaussianVolumeBlocks.h"

#include "BoxBound.h" // etf::MaximumGaussianOverBox

#include "vtkDataArray.h"
#include "vtkImageData.h"

#include <algorithm>
#include <cmath>
#include <limits>

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeBlocks::GetBlockCounts(int counts[3]) const
{
  std::copy(this->Counts, this->Counts + 3, counts);
}

int vtkEllipsoidalGaussianVolumeBlocks::GetNumberOfBlocks() const
{
  return this->Counts[0] * this->Counts[1] * this->Counts[2];
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeBlocks::Update(
  vtkImageData* input, vtkDataArray* scalars, bool twoFields, const int components[2])
{
  const int c1 = twoFields ? components[1] : -1;
  if (scalars == this->BuiltScalars && scalars->GetMTime() == this->BuiltScalarsMTime &&
    input->GetMTime() == this->BuiltInputMTime && twoFields == this->BuiltTwoFields &&
    components[0] == this->BuiltComponents[0] && c1 == this->BuiltComponents[1])
  {
    return false;
  }
  this->BuiltComponents[0] = components[0];
  this->BuiltComponents[1] = c1;
  this->ComputeBoxes(input, scalars, twoFields);
  this->BuiltScalars = scalars;
  this->BuiltScalarsMTime = scalars->GetMTime();
  this->BuiltInputMTime = input->GetMTime();
  this->BuiltTwoFields = twoFields;
  return true;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeBlocks::ComputeBoxes(
  vtkImageData* input, vtkDataArray* scalars, bool twoFields)
{
  int dims[3];
  input->GetDimensions(dims);
  double spacing[3];
  input->GetSpacing(spacing);
  const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];

  this->BlockSize = 8;
  auto countFor = [&](int b, int axis) { return std::max(1, (dims[axis] - 1 + b - 1) / b); };
  while (static_cast<long long>(countFor(this->BlockSize, 0)) * countFor(this->BlockSize, 1) *
      countFor(this->BlockSize, 2) >
    32768LL)
  {
    this->BlockSize *= 2;
  }
  const int b = this->BlockSize;
  for (int axis = 0; axis < 3; ++axis)
  {
    this->Counts[axis] = countFor(b, axis);
  }
  this->BlockDiagonal =
    b * std::sqrt(spacing[0] * spacing[0] + spacing[1] * spacing[1] + spacing[2] * spacing[2]);

  // The components read, as floats; non-finite values are counted here (in
  // double, before the cast) and skipped below.
  std::vector<float> c0(n), c1(twoFields ? n : 0);
  this->NonFiniteValues = 0;
  this->Values = twoFields ? 2 * n : n;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v0 = scalars->GetComponent(i, this->BuiltComponents[0]);
    this->NonFiniteValues += std::isfinite(v0) ? 0 : 1;
    c0[i] = static_cast<float>(v0);
    if (twoFields)
    {
      const double v1 = scalars->GetComponent(i, this->BuiltComponents[1]);
      this->NonFiniteValues += std::isfinite(v1) ? 0 : 1;
      c1[i] = static_cast<float>(v1);
    }
  }
  auto at = [&](int i, int j, int k) {
    return c0[i + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k)];
  };

  const int nb = this->GetNumberOfBlocks();
  this->Boxes.assign(4 * static_cast<size_t>(nb), 0.0f);
  this->Empty.assign(static_cast<size_t>(nb), 0);
  for (int bk = 0; bk < this->Counts[2]; ++bk)
  {
    for (int bj = 0; bj < this->Counts[1]; ++bj)
    {
      for (int bi = 0; bi < this->Counts[0]; ++bi)
      {
        // Voxels b*B .. (b+1)*B are the corners of the block's cells; one more
        // on each side covers rounding at block faces.
        int lo[3] = { bi * b - 1, bj * b - 1, bk * b - 1 };
        int hi[3] = { (bi + 1) * b + 1, (bj + 1) * b + 1, (bk + 1) * b + 1 };
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = std::max(lo[a], 0);
          hi[a] = std::min(hi[a], dims[a] - 1);
        }
        float f0lo = std::numeric_limits<float>::max(), f0hi = -f0lo;
        float f1lo = f0lo, f1hi = -f0lo;
        float glo[3] = { f0lo, f0lo, f0lo }, ghi[3] = { -f0lo, -f0lo, -f0lo };
        float gmax = 0.0f;
        for (int k = lo[2]; k <= hi[2]; ++k)
        {
          for (int j = lo[1]; j <= hi[1]; ++j)
          {
            for (int i = lo[0]; i <= hi[0]; ++i)
            {
              const vtkIdType id =
                i + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k);
              if (!std::isfinite(c0[id]) || (twoFields && !std::isfinite(c1[id])))
              {
                continue; // a transparent sample on the GPU
              }
              f0lo = std::min(f0lo, c0[id]);
              f0hi = std::max(f0hi, c0[id]);
              if (twoFields)
              {
                f1lo = std::min(f1lo, c1[id]);
                f1hi = std::max(f1hi, c1[id]);
                continue;
              }
              float g[3];
              g[0] = static_cast<float>((at(std::min(i + 1, dims[0] - 1), j, k) -
                                          at(std::max(i - 1, 0), j, k)) /
                (2.0 * spacing[0]));
              g[1] = static_cast<float>((at(i, std::min(j + 1, dims[1] - 1), k) -
                                          at(i, std::max(j - 1, 0), k)) /
                (2.0 * spacing[1]));
              g[2] = static_cast<float>((at(i, j, std::min(k + 1, dims[2] - 1)) -
                                          at(i, j, std::max(k - 1, 0))) /
                (2.0 * spacing[2]));
              if (!std::isfinite(g[0]) || !std::isfinite(g[1]) || !std::isfinite(g[2]))
              {
                continue; // its stencil reads a non-finite voxel
              }
              for (int a = 0; a < 3; ++a)
              {
                glo[a] = std::min(glo[a], g[a]);
                ghi[a] = std::max(ghi[a], g[a]);
              }
              gmax = std::max(gmax, std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]));
            }
          }
        }
        const int block = bi + this->Counts[0] * (bj + this->Counts[1] * bk);
        if (f0lo > f0hi || (!twoFields && glo[0] > ghi[0]))
        {
          this->Empty[block] = 1; // no finite feature: nothing to draw here
          continue;
        }
        if (!twoFields)
        {
          // |g| >= distance from the origin to the box of gradient components.
          double near2 = 0.0;
          for (int a = 0; a < 3; ++a)
          {
            double d = glo[a] > 0.0f ? glo[a] : (ghi[a] < 0.0f ? -ghi[a] : 0.0);
            near2 += d * d;
          }
          f1lo = static_cast<float>(std::sqrt(near2));
          f1hi = gmax;
        }
        float* box = &this->Boxes[4 * static_cast<size_t>(block)];
        // Widen by a float ulp-scale margin: the GPU interpolates in float.
        const float m0 = 1e-4f * (std::abs(f0lo) + std::abs(f0hi)) + 1e-6f;
        const float m1 = 1e-4f * (std::abs(f1lo) + std::abs(f1hi)) + 1e-6f;
        box[0] = f0lo - m0;
        box[1] = f0hi + m0;
        box[2] = f1lo - m1;
        box[3] = f1hi + m1;
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeBlocks::ComputeActiveFlags(
  const std::vector<Gaussian>& gaussians, double rayDepth, double listDepth, bool lists)
{
  this->ActiveBlocks = 0;
  this->EmptyBlocks = 0;
  this->ListEntries = 0;
  const int nb = this->GetNumberOfBlocks();
  const int count = std::min(static_cast<int>(gaussians.size()), MaximumListFunctions);
  this->ListsBuilt = lists;
  if (lists)
  {
    this->Lists.assign(2 * static_cast<size_t>(nb), 0u);
  }
  else
  {
    this->Lists.clear();
    this->Lists.shrink_to_fit();
  }
  this->ExtinctionTexels.assign(2 * static_cast<size_t>(nb), 0.0f);
  std::vector<double> bounds(count);
  std::vector<int> order(count);
  for (int block = 0; block < nb; ++block)
  {
    if (this->Empty[block])
    {
      ++this->EmptyBlocks; // kappa_b = 0: nothing to draw here
      continue;
    }
    const float* box = this->GetBox(block);
    const double lo[2] = { box[0], box[2] };
    const double hi[2] = { box[1], box[3] };
    double kappa = 0.0;
    for (int j = 0; j < count; ++j)
    {
      const Gaussian& g = gaussians[j];
      bounds[j] = g.Tau * etf::MaximumGaussianOverBox(g.Center, g.Whitening, lo, hi);
      kappa += bounds[j];
    }
    // Rounded up to float: the shader's charge must not be below the bound.
    float* texel = &this->ExtinctionTexels[2 * static_cast<size_t>(block)];
    texel[0] = std::nextafter(static_cast<float>(kappa), std::numeric_limits<float>::max());
    if (!(kappa > 0.0))
    {
      texel[0] = 0.0f;
      ++this->EmptyBlocks;
      continue; // every ETF dropped: the list stays empty
    }
    if (kappa * this->BlockDiagonal > rayDepth)
    {
      ++this->ActiveBlocks;
    }
    if (!lists)
    {
      continue; // no list: nothing dropped (texel[1] stays 0)
    }
    // The list: drop the smallest bounds while their sum over the block's
    // diagonal stays within listDepth.
    for (int j = 0; j < count; ++j)
    {
      order[j] = j;
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) { return bounds[a] < bounds[b]; });
    double dropped = 0.0;
    unsigned int* list = &this->Lists[2 * static_cast<size_t>(block)];
    for (int j : order)
    {
      if ((dropped + bounds[j]) * this->BlockDiagonal <= listDepth)
      {
        dropped += bounds[j];
        continue;
      }
      list[j / 32] |= 1u << (j % 32);
      ++this->ListEntries;
    }
    texel[1] = dropped > 0.0
      ? std::nextafter(static_cast<float>(dropped), std::numeric_limits<float>::max())
      : 0.0f;
  }
}
