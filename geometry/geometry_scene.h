#pragma once
// The ray-traceable geometry of a scene: shapes added one by one (each gets
// a shape index, 0, 1, 2, ... in order of addition), then commit(), after
// which the scene is read-only and every const member is thread-safe.
//
// Built on Embree 3 with its own RTCDevice and RTCScene (RAII, move-only, no
// global device). Triangle meshes use Embree's triangles, rectangles its
// quads (exact: a rectangle is a planar quad); spheres and disks are Embree
// user geometry intersected exactly (shape_intersection.h), never
// tessellated. The scene is built in Embree's robust mode, so edges shared
// by rectangles or triangles with bit-identical vertices are watertight.
// Embree's geometry ID of a shape is its shape index. At commit every
// rectangle and mesh triangle also gets the constants its hits and light
// samples share (prepared_rectangle.h, prepared_triangle.h: 36 bytes per
// triangle), so the per-hit code does not recompute normals, areas or frames.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/disk.h"
#include "geometry/ray.h"
#include "geometry/rectangle.h"
#include "geometry/shape.h"
#include "geometry/shape_sampling.h"
#include "geometry/sphere.h"
#include "geometry/surface_hit.h"
#include "geometry/triangle_mesh.h"

namespace candela {

class GeometryScene {
 public:
  // embree_config is passed to rtcNewDevice (e.g. "threads=4"); empty for defaults.
  explicit GeometryScene(const std::string& embree_config = {});
  ~GeometryScene();
  GeometryScene(GeometryScene&&) noexcept;
  GeometryScene& operator=(GeometryScene&&) noexcept;
  GeometryScene(const GeometryScene&) = delete;
  GeometryScene& operator=(const GeometryScene&) = delete;

  // Validate the shape (std::invalid_argument on bad input) and return its
  // shape index. std::logic_error after commit().
  std::uint32_t add_rectangle(const Rectangle& rectangle);
  std::uint32_t add_disk(const Disk& disk);
  std::uint32_t add_sphere(const Sphere& sphere);
  // Degenerate (zero-area) triangles are dropped with a message in warnings();
  // hits and samples still report triangle indices of the mesh as given.
  // Throws std::invalid_argument when no triangle is left.
  std::uint32_t add_mesh(TriangleMesh mesh);

  // Builds the acceleration structure (and the meshes' area tables). Once.
  void commit();
  bool committed() const;

  // Nearest hit in [ray.tmin, ray.tmax]. Requires commit() (std::logic_error).
  std::optional<SurfaceHit> intersect(const Ray& ray) const;
  // Any hit in [ray.tmin, ray.tmax], or in [ray.tmin, tmax] for the overload.
  bool occluded(const Ray& ray) const;
  bool occluded(const Ray& ray, float tmax) const;

  std::size_t shape_count() const;
  // The shape as stored (meshes without their degenerate triangles).
  const Shape& shape(std::uint32_t shape_index) const;
  double shape_area(std::uint32_t shape_index) const;

  // Light sampling; require commit(); std::out_of_range for a bad index.
  // A point on the shape as seen from ref, density per steradian (see
  // shape_sampling.h), or nullopt where that density is infinite.
  std::optional<ShapeSample> sample_shape(std::uint32_t shape_index, const glm::vec3& ref,
                                          glm::vec2 u) const;
  // A point uniformly distributed by area over the whole shape.
  AreaSample sample_shape_area(std::uint32_t shape_index, glm::vec2 u) const;
  // The density sample_shape has for point (with unit normal) on the shape, per steradian.
  float shape_pdf(std::uint32_t shape_index, const glm::vec3& ref, const glm::vec3& point,
                  const glm::vec3& normal) const;

  // Messages about input that was repaired (e.g. dropped triangles), in order.
  const std::vector<std::string>& warnings() const;

  // The committed Embree scene and its device, owned by this object, for
  // direct rtcIntersect1 calls (benchmarks). Geometry ID == shape index;
  // hit u, v are Embree's (quad / barycentric); primID of meshes counts the
  // kept triangles only. Null before commit().
  RTCScene embree_scene() const;
  RTCDevice embree_device() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  // null only in a moved-from scene
};

}  // namespace candela
