#pragma once
// Exact ray-shape intersection for the analytic shapes (double precision, no
// tessellation), and the full local geometry (SurfaceHit) at a hit on any
// shape. GeometryScene uses these from its Embree callbacks; they are public
// so tests and tools can use the same reference.

#include <cstddef>
#include <optional>

#include <glm/vec3.hpp>

#include "geometry/disk.h"
#include "geometry/prepared_rectangle.h"
#include "geometry/prepared_triangle.h"
#include "geometry/ray.h"
#include "geometry/rectangle.h"
#include "geometry/sphere.h"
#include "geometry/surface_hit.h"
#include "geometry/triangle_mesh.h"

namespace candela {

// Nearest t in [tmin, tmax] where origin + t direction meets the shape
// (direction need not be unit), or nullopt. Spheres use the cancellation-free
// discriminant |f - (f.d/d.d) d|^2 (Haines et al., Ray Tracing Gems ch. 7)
// and the stable quadratic root pair.
std::optional<double> intersect_sphere(const Sphere& sphere, const glm::dvec3& origin,
                                       const glm::dvec3& direction, double tmin, double tmax);
std::optional<double> intersect_disk(const Disk& disk, const glm::dvec3& origin,
                                     const glm::dvec3& direction, double tmin, double tmax);
// Reference only (GeometryScene traces rectangles as Embree quads, which are
// exact for planar quads): t, and (u, v) in the edge1/edge2 parametrization.
struct RectangleIntersection {
  double t = 0.0, u = 0.0, v = 0.0;
};
std::optional<RectangleIntersection> intersect_rectangle(const Rectangle& rectangle,
                                                         const glm::dvec3& origin,
                                                         const glm::dvec3& direction,
                                                         double tmin, double tmax);

// The local geometry of a hit found at distance t along ray. For the analytic
// shapes the point origin + t direction is projected back onto the exact
// surface; for rectangles (u, v) and triangles (b1, b2 barycentrics of v1, v2)
// the point is interpolated from the parameters. shape_index is left 0 and
// primitive_index is the given triangle for meshes.
SurfaceHit sphere_hit(const Sphere& sphere, const Ray& ray, float t);
SurfaceHit disk_hit(const Disk& disk, const Ray& ray, float t);
SurfaceHit rectangle_hit(const Rectangle& rectangle, float t, float u, float v);
SurfaceHit triangle_hit(const TriangleMesh& mesh, std::size_t triangle, float t, float b1,
                        float b2);
// The same from the quantities prepared once per shape (GeometryScene's
// path): identical results, without recomputing normals, areas and frames.
SurfaceHit rectangle_hit(const PreparedRectangle& rectangle, float t, float u, float v);
SurfaceHit triangle_hit(const TriangleMesh& mesh, const PreparedTriangle& prepared, std::size_t triangle,
                        float t, float b1, float b2);
// The same written into hit, which must be default-constructed: GeometryScene
// builds the hit in the optional it returns, since copying a just-written hit
// costs a store-forwarding stall (its fields stored one by one, loaded 16 bytes
// at a time).
void rectangle_hit(const PreparedRectangle& rectangle, float t, float u, float v, SurfaceHit& hit);
void triangle_hit(const TriangleMesh& mesh, const PreparedTriangle& prepared, std::size_t triangle, float t, float b1,
                  float b2, SurfaceHit& hit);

}  // namespace candela
