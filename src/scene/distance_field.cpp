// The only translation unit that includes OpenVDB.
#include "skein/scene/distance_field.h"

#include "skein/error.h"
#include "skein/progress.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace skein::scene {

namespace {
// Serial numbers of grids, never reused (see threadAccessor).
std::atomic<std::uint64_t> nextGridSerial{1};
}  // namespace

struct DistanceField::Impl {
  openvdb::FloatGrid::Ptr grid;
  std::uint64_t gridSerial = nextGridSerial.fetch_add(2);  // the far grid's is gridSerial + 1
  double voxel = 0.0;
  double band = 0.0;
  openvdb::FloatGrid::Ptr far;  // the coarse level (null when off)
  double farVoxel = 0.0;
  double farBand = 0.0;
  double farCell = 0.0;  // the proxy's clustering cell (0 when off)
};

namespace {

// OpenVDB's progress and cancellation hook, mapped onto [lo, hi] of a Progress. The voxelization
// (OpenVDB's first 30 %) asks once per triangle, from several threads: those calls are counted
// against the triangle count; the later stages report their own percentages.
class ProgressInterrupter final : public openvdb::util::NullInterrupter {
 public:
  ProgressInterrupter(Progress* progress, double lo, double hi, std::size_t triangles)
      : progress_(progress), lo_(lo), hi_(hi), triangles_(std::max<std::size_t>(triangles, 1)) {}
  bool wasInterrupted(int percent) override {
    if (progress_ == nullptr) {
      return false;
    }
    double done = 0.0;
    if (percent >= 0) {
      done = percent / 100.0;
    } else {
      const std::size_t n = asked_.fetch_add(1, std::memory_order_relaxed) + 1;
      if (n % 1024 != 0) {  // a relaxed count; the Progress itself only every 1024 triangles
        return progress_->cancelled();
      }
      done = 0.3 * std::min(1.0, static_cast<double>(n) / static_cast<double>(triangles_));
    }
    progress_->set(lo_ + (hi_ - lo_) * done);
    return progress_->cancelled();
  }

 private:
  Progress* progress_;
  double lo_;
  double hi_;
  std::size_t triangles_;
  std::atomic<std::size_t> asked_{0};
};

// The unsigned distance field of the mesh on voxels of `voxel` out to `band` (world units),
// reporting to `progress` over [lo, hi]. Throws Cancelled when the progress was cancelled.
openvdb::FloatGrid::Ptr buildGrid(const std::vector<openvdb::Vec3s>& points,
                                  const std::vector<openvdb::Vec3I>& triangles, double voxel,
                                  double band, Progress* progress, double lo, double hi) {
  const openvdb::math::Transform::Ptr xform =
      openvdb::math::Transform::createLinearTransform(voxel);
  ProgressInterrupter interrupter(progress, lo, hi, triangles.size());
  // Through the base class: the instantiation OpenVDB's library holds, calling ours virtually.
  openvdb::util::NullInterrupter& base = interrupter;
  openvdb::FloatGrid::Ptr grid = openvdb::tools::meshToUnsignedDistanceField<openvdb::FloatGrid>(
      base, *xform, points, triangles, {}, static_cast<float>(band / voxel));
  if (progress != nullptr) {
    if (progress->cancelled()) {
      throw Cancelled("distance field: the build was cancelled");
    }
    progress->set(hi);
  }
  return grid;
}

// This thread's accessor of the grid numbered `serial`, kept across queries so that its cached
// nodes serve the next query nearby (a fresh accessor walks the tree from the root each time).
// Grid serials are never reused, so an accessor of a destroyed grid is never matched again (an
// unsafe accessor's destructor does not touch its tree); the few slots cycle.
const openvdb::FloatGrid::ConstUnsafeAccessor& threadAccessor(const openvdb::FloatGrid& grid,
                                                              std::uint64_t serial) {
  struct Slot {
    std::uint64_t serial = 0;
    std::optional<openvdb::FloatGrid::ConstUnsafeAccessor> accessor;
  };
  constexpr std::size_t kSlots = 8;
  thread_local std::array<Slot, kSlots> slots;
  thread_local std::size_t next = 0;
  for (Slot& slot : slots) {
    if (slot.serial == serial) {
      return *slot.accessor;
    }
  }
  Slot& slot = slots[next];
  next = (next + 1) % kSlots;
  slot.accessor.emplace(grid.getConstUnsafeAccessor());
  slot.serial = serial;
  return *slot.accessor;
}

// The voxel cell of a world point on voxels of `voxel` (index space is p / voxel): its lowest
// corner, and the point's weights in it, each in [0, 1).
struct Cell {
  openvdb::Coord corner;
  Vec3 weight;
};
Cell cellOf(const Vec3& p, double voxel) {
  const Vec3 index = p / voxel;
  const Vec3 base = index.array().floor();
  return {
      openvdb::Coord(static_cast<openvdb::Int32>(base.x()), static_cast<openvdb::Int32>(base.y()),
                     static_cast<openvdb::Int32>(base.z())),
      index - base};
}

// A trilinear value as a lookup returns it: in single precision (the grid's), and `band` where it
// reads the background (outside the band, the band width in single precision).
double asStored(double trilinear, double band) {
  const double d = static_cast<float>(trilinear);
  return d >= static_cast<float>(band) * (1.0 - 1e-6) ? band : d;
}

// The trilinear value of `grid` at world point p, `band` where it is at the background (beyond
// the band). The grid's transform is a uniform scale by `voxel` (buildGrid's), so index space is
// p / voxel. A 2 x 2 x 2 stencil inside one leaf (7 in 8 per axis) is read from the leaf's
// buffer directly; else each corner through the accessor, whose cached nodes the lookups share.
// An unsafe (unregistered) accessor: the grid is never modified after the build.
double sampleGrid(const openvdb::FloatGrid::ConstUnsafeAccessor& accessor, double voxel,
                  double band, const Vec3& p) {
  const Cell cell = cellOf(p, voxel);
  const openvdb::Coord c = cell.corner;
  const Vec3 w = cell.weight;
  std::array<float, 8> v{};  // corner (dx, dy, dz) at 4 dx + 2 dy + dz
  constexpr openvdb::Int32 kLast = openvdb::FloatTree::LeafNodeType::DIM - 1;
  if ((c.x() & kLast) != kLast && (c.y() & kLast) != kLast && (c.z() & kLast) != kLast) {
    if (const auto* leaf = accessor.probeConstLeaf(c)) {
      // Leaf offsets: x * DIM^2 + y * DIM + z.
      constexpr openvdb::Index kDim = openvdb::FloatTree::LeafNodeType::DIM;
      const float* data = leaf->buffer().data();
      const openvdb::Index o = openvdb::FloatTree::LeafNodeType::coordToOffset(c);
      for (openvdb::Index k = 0; k < 8; ++k) {
        v[k] = data[o + ((k >> 2U) & 1U) * kDim * kDim + ((k >> 1U) & 1U) * kDim + (k & 1U)];
      }
    } else {
      v.fill(accessor.getValue(c));  // one tile or the background holds all eight
    }
  } else {
    for (int k = 0; k < 8; ++k) {
      v[static_cast<std::size_t>(k)] =
          accessor.getValue(c.offsetBy((k >> 2) & 1, (k >> 1) & 1, k & 1));
    }
  }
  const auto lerp = [](double a, double b, double t) { return a + t * (b - a); };
  const double x0 = lerp(lerp(v[0], v[1], w.z()), lerp(v[2], v[3], w.z()), w.y());
  const double x1 = lerp(lerp(v[4], v[5], w.z()), lerp(v[6], v[7], w.z()), w.y());
  return asStored(lerp(x0, x1, w.x()), band);
}

// The central differences over one voxel of sampleGrid at p (what six calls of it at p +- voxel
// along the axes give, up to rounding), from the 32 voxels those lookups read: the 2 x 2 x 2
// cell of p and the four beyond each of its faces. All seven points share p's cell weights, so
// each axis needs four bilinear slices across it. Read from one leaf's buffer when the stencil
// fits in it (5 in 8 per axis), else through the accessor. Each lookup is capped at `cap` (as
// farDistance caps the coarse level's).
Vec3 gridGradient(const openvdb::FloatGrid::ConstUnsafeAccessor& accessor, double voxel,
                  double band, double cap, const Vec3& p) {
  const Cell cell = cellOf(p, voxel);
  const openvdb::Coord c = cell.corner;
  const Vec3 w = cell.weight;
  using Leaf = openvdb::FloatTree::LeafNodeType;
  constexpr openvdb::Int32 kMask = Leaf::DIM - 1;
  constexpr auto kDim = static_cast<openvdb::Int32>(Leaf::DIM);
  const Leaf* leaf = nullptr;
  openvdb::Int32 origin = 0;  // the buffer offset of c in `leaf`
  const auto inside = [&](openvdb::Int32 x) { return (x & kMask) >= 1 && (x & kMask) <= kDim - 3; };
  if (inside(c.x()) && inside(c.y()) && inside(c.z())) {
    leaf = accessor.probeConstLeaf(c);
    if (leaf == nullptr) {
      return Vec3::Zero();  // one tile or the background holds the whole stencil: constant
    }
    origin = static_cast<openvdb::Int32>(Leaf::coordToOffset(c));
  }
  // The voxel at c + (dx, dy, dz), each offset in [-1, 2].
  const auto at = [&](openvdb::Int32 dx, openvdb::Int32 dy, openvdb::Int32 dz) -> double {
    if (leaf != nullptr) {
      return leaf->buffer().data()[origin + dx * kDim * kDim + dy * kDim + dz];
    }
    return accessor.getValue(c.offsetBy(dx, dy, dz));
  };
  const auto lerp = [](double a, double b, double t) { return a + t * (b - a); };
  // A trilinear value as sampleGrid returns it, capped.
  const auto clamp = [band, cap](double d) { return std::min(asStored(d, band), cap); };
  // The central difference along axis `axis`: slices at -1, 0, 1, 2 across it, each the bilinear
  // value of its 2 x 2 voxels at the other two axes' weights.
  const auto along = [&](int axis) {
    std::array<double, 4> slice{};
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (int k = 0; k < 4; ++k) {
      std::array<double, 4> corner{};
      for (int q = 0; q < 4; ++q) {
        std::array<openvdb::Int32, 3> o{};
        o[static_cast<std::size_t>(axis)] = k - 1;
        o[static_cast<std::size_t>(u)] = (q >> 1) & 1;
        o[static_cast<std::size_t>(v)] = q & 1;
        corner[static_cast<std::size_t>(q)] = at(o[0], o[1], o[2]);
      }
      slice[static_cast<std::size_t>(k)] =
          lerp(lerp(corner[0], corner[1], w[v]), lerp(corner[2], corner[3], w[v]), w[u]);
    }
    const double plus = clamp(lerp(slice[2], slice[3], w[axis]));
    const double minus = clamp(lerp(slice[0], slice[1], w[axis]));
    return (plus - minus) / (2.0 * voxel);
  };
  return {along(0), along(1), along(2)};
}

// The mesh with its vertices clustered on a grid of `cell` (each vertex moves to the mean of its
// cell's vertices; triangles that collapse are dropped), as OpenVDB's points and triangles. Every
// point of it is within a cell diagonal of the mesh and back, so on voxels of several cells its
// distance field is the mesh's to a fraction of a voxel, and voxelizing it costs far less than
// the original's (OpenVDB voxelizes every triangle on its own). Deterministic: clusters are
// numbered in vertex order.
void clusteredMesh(const mesh::TriangleMesh& mesh, const Vec3& origin, double cell,
                   std::vector<openvdb::Vec3s>& points, std::vector<openvdb::Vec3I>& triangles) {
  std::unordered_map<std::uint64_t, openvdb::Index32> clusterOf;
  clusterOf.reserve(mesh.vertices.size());
  std::vector<openvdb::Index32> vertexCluster(mesh.vertices.size());
  std::vector<Vec3> sum;
  std::vector<double> count;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3 q = ((mesh.vertices[i] - origin) / cell).array().floor();
    const auto key = (static_cast<std::uint64_t>(q.x()) & 0x1FFFFFU) |
                     ((static_cast<std::uint64_t>(q.y()) & 0x1FFFFFU) << 21U) |
                     ((static_cast<std::uint64_t>(q.z()) & 0x1FFFFFU) << 42U);
    const auto [it, added] = clusterOf.try_emplace(key, static_cast<openvdb::Index32>(sum.size()));
    if (added) {
      sum.emplace_back(Vec3::Zero());
      count.push_back(0.0);
    }
    vertexCluster[i] = it->second;
    sum[it->second] += mesh.vertices[i];
    count[it->second] += 1.0;
  }
  points.clear();
  points.reserve(sum.size());
  for (std::size_t c = 0; c < sum.size(); ++c) {
    const Vec3 v = sum[c] / count[c];
    points.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()),
                        static_cast<float>(v.z()));
  }
  triangles.clear();
  for (const Vec3i& t : mesh.triangles) {
    const openvdb::Index32 a = vertexCluster[static_cast<std::size_t>(t[0])];
    const openvdb::Index32 b = vertexCluster[static_cast<std::size_t>(t[1])];
    const openvdb::Index32 c = vertexCluster[static_cast<std::size_t>(t[2])];
    if (a != b && b != c && a != c) {
      triangles.emplace_back(a, b, c);
    }
  }
}

}  // namespace

DistanceField::DistanceField(const mesh::TriangleMesh& mesh, const DistanceFieldOptions& options,
                             Progress* progress)
    : impl_(std::make_unique<Impl>()) {
  static std::once_flag initialised;
  std::call_once(initialised, [] { openvdb::initialize(); });
  for (const double v :
       {options.voxelSize, options.bandWidth, options.farVoxelSize, options.farBandWidth}) {
    if (!std::isfinite(v) || v < 0.0) {
      throw InputError(
          "distance field: expected a finite, non-negative voxel size and band "
          "width (0 for the default), found " +
          std::to_string(v));
    }
  }
  const geometry::BoundingBox box = mesh.bounds();
  const double diagonal = std::max(box.diagonal(), 1e-12);
  impl_->voxel = options.voxelSize > 0.0 ? options.voxelSize : diagonal / 128.0;
  impl_->band = options.bandWidth > 0.0 ? options.bandWidth : 16.0 * impl_->voxel;
  impl_->farVoxel = options.farVoxelSize > 0.0 ? options.farVoxelSize : diagonal / 32.0;
  impl_->farBand = options.farBandWidth > 0.0 ? options.farBandWidth : diagonal / 2.0;
  // The band around the surface holds about (area / voxel^2) * (2 * band / voxel) voxels.
  double area = 0.0;
  for (const Vec3i& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    area += 0.5 * (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                      .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a)
                      .norm();
  }
  const double fineEstimate =
      (area / (impl_->voxel * impl_->voxel) + 1.0) * (2.0 * impl_->band / impl_->voxel + 1.0);
  double estimate = fineEstimate;
  if (impl_->farBand > impl_->band) {
    // The coarse level fills at most the box grown by its band.
    const Vec3 side =
        box.max - box.min + Vec3::Constant(2.0 * (impl_->farBand + 2.0 * impl_->farVoxel));
    estimate += side.prod() / (impl_->farVoxel * impl_->farVoxel * impl_->farVoxel) +
                (area / (impl_->farVoxel * impl_->farVoxel) + 1.0);
  }
  if (estimate > static_cast<double>(options.maxVoxels)) {
    throw InputError("distance field: about " + std::to_string(static_cast<long long>(estimate)) +
                     " voxels for voxel size " + std::to_string(impl_->voxel) + " and band " +
                     std::to_string(impl_->band) + "; the limit is " +
                     std::to_string(options.maxVoxels));
  }
  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) {
    points.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()),
                        static_cast<float>(v.z()));
  }
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const Vec3i& t : mesh.triangles) {
    triangles.emplace_back(static_cast<openvdb::Index32>(t[0]), static_cast<openvdb::Index32>(t[1]),
                           static_cast<openvdb::Index32>(t[2]));
  }
  // The fine level's share of the work, by its share of the voxels.
  const double fineShare = fineEstimate / estimate;
  impl_->grid = buildGrid(points, triangles, impl_->voxel, impl_->band, progress, 0.0, fineShare);
  if (impl_->farBand > impl_->band) {
    // Two voxels beyond the reported band, so that every trilinear lookup closer than farBand
    // reads active voxels only (none of the background, which would pull the value down).
    // On a proxy clustered to a quarter of the coarse voxel (at most the fine voxel).
    std::vector<openvdb::Vec3s> proxyPoints;
    std::vector<openvdb::Vec3I> proxyTriangles;
    impl_->farCell = std::min(impl_->voxel, 0.25 * impl_->farVoxel);
    clusteredMesh(mesh, box.min, impl_->farCell, proxyPoints, proxyTriangles);
    impl_->far = buildGrid(proxyPoints, proxyTriangles, impl_->farVoxel,
                           impl_->farBand + 2.0 * impl_->farVoxel, progress, fineShare, 1.0);
  } else {
    impl_->farVoxel = impl_->voxel;
    impl_->farBand = impl_->band;
  }
}

DistanceField::~DistanceField() = default;
DistanceField::DistanceField(DistanceField&& other) noexcept = default;
DistanceField& DistanceField::operator=(DistanceField&& other) noexcept = default;

double DistanceField::distance(const Vec3& p) const {
  return sampleGrid(threadAccessor(*impl_->grid, impl_->gridSerial), impl_->voxel, impl_->band, p);
}

Vec3 DistanceField::gradient(const Vec3& p) const {
  return gridGradient(threadAccessor(*impl_->grid, impl_->gridSerial), impl_->voxel, impl_->band,
                      std::numeric_limits<double>::infinity(), p);
}

double DistanceField::farDistance(const Vec3& p) const {
  if (!impl_->far) {
    return distance(p);
  }
  return std::min(sampleGrid(threadAccessor(*impl_->far, impl_->gridSerial + 1), impl_->farVoxel,
                             impl_->farBand + 2.0 * impl_->farVoxel, p),
                  impl_->farBand);
}

Vec3 DistanceField::farGradient(const Vec3& p) const {
  if (!impl_->far) {
    return gradient(p);  // farDistance is distance (and the coarse voxel the fine one)
  }
  return gridGradient(threadAccessor(*impl_->far, impl_->gridSerial + 1), impl_->farVoxel,
                      impl_->farBand + 2.0 * impl_->farVoxel, impl_->farBand, p);
}

double DistanceField::farVoxelSize() const {
  return impl_->farVoxel;
}

double DistanceField::farBandWidth() const {
  return impl_->farBand;
}

double DistanceField::farProxyCell() const {
  return impl_->farCell;
}

double DistanceField::voxelSize() const {
  return impl_->voxel;
}

double DistanceField::bandWidth() const {
  return impl_->band;
}

std::size_t DistanceField::activeVoxels() const {
  return static_cast<std::size_t>(impl_->grid->activeVoxelCount()) +
         (impl_->far ? static_cast<std::size_t>(impl_->far->activeVoxelCount()) : 0U);
}

std::size_t DistanceField::memoryBytes() const {
  return static_cast<std::size_t>(impl_->grid->memUsage()) +
         (impl_->far ? static_cast<std::size_t>(impl_->far->memUsage()) : 0U);
}

}  // namespace skein::scene
