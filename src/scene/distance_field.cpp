// The only translation unit that includes OpenVDB.
#include "skein/scene/distance_field.h"

#include "skein/error.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>

#include <cmath>
#include <mutex>
#include <string>

namespace skein::scene {

struct DistanceField::Impl {
  openvdb::FloatGrid::Ptr grid;
  double voxel = 0.0;
  double band = 0.0;
};

DistanceField::DistanceField(const mesh::TriangleMesh& mesh, const DistanceFieldOptions& options)
    : impl_(std::make_unique<Impl>()) {
  static std::once_flag initialised;
  std::call_once(initialised, [] { openvdb::initialize(); });
  for (const double v : {options.voxelSize, options.bandWidth}) {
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
  // The band around the surface holds about (area / voxel^2) * (2 * band / voxel) voxels.
  double area = 0.0;
  for (const Vec3i& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    area += 0.5 * (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                      .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a)
                      .norm();
  }
  const double estimate =
      (area / (impl_->voxel * impl_->voxel) + 1.0) * (2.0 * impl_->band / impl_->voxel + 1.0);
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
  const openvdb::math::Transform::Ptr xform =
      openvdb::math::Transform::createLinearTransform(impl_->voxel);
  impl_->grid = openvdb::tools::meshToUnsignedDistanceField<openvdb::FloatGrid>(
      *xform, points, triangles, {}, static_cast<float>(impl_->band / impl_->voxel));
}

DistanceField::~DistanceField() = default;
DistanceField::DistanceField(DistanceField&& other) noexcept = default;
DistanceField& DistanceField::operator=(DistanceField&& other) noexcept = default;

double DistanceField::distance(const Vec3& p) const {
  const openvdb::tools::GridSampler<openvdb::FloatGrid, openvdb::tools::BoxSampler> sampler(
      *impl_->grid);
  const double d = sampler.wsSample(openvdb::Vec3R(p.x(), p.y(), p.z()));
  // The background (outside the band) is the band width in single precision.
  return d >= static_cast<float>(impl_->band) * (1.0 - 1e-6) ? impl_->band : d;
}

Vec3 DistanceField::gradient(const Vec3& p) const {
  const double h = impl_->voxel;
  Vec3 g;
  for (int k = 0; k < 3; ++k) {
    Vec3 e = Vec3::Zero();
    e[k] = h;
    g[k] = (distance(p + e) - distance(p - e)) / (2.0 * h);
  }
  return g;
}

double DistanceField::voxelSize() const {
  return impl_->voxel;
}

double DistanceField::bandWidth() const {
  return impl_->band;
}

std::size_t DistanceField::activeVoxels() const {
  return static_cast<std::size_t>(impl_->grid->activeVoxelCount());
}

std::size_t DistanceField::memoryBytes() const {
  return static_cast<std::size_t>(impl_->grid->memUsage());
}

}  // namespace skein::scene
