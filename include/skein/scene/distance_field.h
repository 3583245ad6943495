#pragma once
// The Euclidean distance to a triangle mesh, sampled on a sparse voxel grid around it (OpenVDB's
// narrow-band unsigned distance field, built on the CPU). One field per object, so adding or
// removing an object rebuilds only that object's field. Queries are trilinear, const, and safe
// to call from several threads at once.

#include "skein/geometry/bounding_box.h"
#include "skein/mesh/triangle_mesh.h"
#include "skein/progress.h"
#include "skein/types.h"

#include <cstddef>
#include <memory>

namespace skein::scene {

struct DistanceFieldOptions {
  double voxelSize = 0.0;  // world units; 0 = the mesh's bounding-box diagonal / 128
  double bandWidth = 0.0;  // world units of valid distances around the surface; 0 = 16 voxels
  std::size_t maxVoxels = 200'000'000;  // refuse a field whose band would hold more (memory)
  // A second, coarse level for points beyond the band (farDistance): the same unsigned distance
  // on voxels of farVoxelSize out to farBandWidth. Either 0 = the default; farBandWidth below
  // bandWidth turns the level off (farDistance() is then bandWidth() beyond the band).
  double farVoxelSize = 0.0;  // world units; 0 = the mesh's bounding-box diagonal / 32
  double farBandWidth = 0.0;  // world units; 0 = the bounding-box diagonal / 2
};

class DistanceField {
 public:
  // Builds the field of a validated world-space mesh. Throws InputError when the options are not
  // finite and positive (0 picks the default), or when the estimated voxel count exceeds
  // maxVoxels (naming both numbers). With `progress`, reports how far the build has got (by
  // voxels: the fine level, then the coarse one) and stops with Cancelled when it is cancelled.
  explicit DistanceField(const mesh::TriangleMesh& mesh, const DistanceFieldOptions& options = {},
                         Progress* progress = nullptr);
  ~DistanceField();
  DistanceField(DistanceField&& other) noexcept;
  DistanceField& operator=(DistanceField&& other) noexcept;
  DistanceField(const DistanceField&) = delete;
  DistanceField& operator=(const DistanceField&) = delete;

  // The distance from p to the mesh, accurate to about a voxel; bandWidth() for points farther
  // than the band.
  double distance(const Vec3& p) const;
  // True when p lies within the band, where distance() is a real distance.
  bool inBand(const Vec3& p) const { return distance(p) < bandWidth(); }
  // The gradient of the distance at p by central differences over one voxel (unit length near
  // the surface, zero outside the band).
  Vec3 gradient(const Vec3& p) const;

  // The distance from p to the mesh where p lies beyond the band: the coarse level's value,
  // accurate to about (farVoxelSize^2 / distance) away from the surface; farBandWidth() beyond
  // the coarse level. Within the band it is the coarse value too (use distance() there).
  double farDistance(const Vec3& p) const;
  // The gradient of farDistance by central differences over one coarse voxel.
  Vec3 farGradient(const Vec3& p) const;

  double voxelSize() const;
  double bandWidth() const;
  // The coarse level's voxel and reach (farBandWidth() == bandWidth() when it is off).
  double farVoxelSize() const;
  double farBandWidth() const;
  // The cell edge (world units) the far level's proxy mesh is clustered on: every point of the
  // mesh is within sqrt(3) * farProxyCell() of the proxy and back (min(voxelSize(),
  // farVoxelSize() / 4)); 0 when the far level is off.
  double farProxyCell() const;
  // Active voxels and the memory the grids use (both levels), in bytes.
  std::size_t activeVoxels() const;
  std::size_t memoryBytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skein::scene
