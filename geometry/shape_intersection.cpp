#include "geometry/shape_intersection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "geometry/frame.h"
#include "geometry/surface_point.h"

namespace candela {

std::optional<double> intersect_sphere(const Sphere& sphere, const glm::dvec3& origin,
                                       const glm::dvec3& direction, double tmin, double tmax) {
  const glm::dvec3 f = origin - glm::dvec3(sphere.center);
  const double r = sphere.radius;
  const double a = glm::dot(direction, direction);
  const double b = glm::dot(f, direction);  // half the linear coefficient
  // Squared distance from the center to the line, computed directly rather
  // than as b^2 - a c (which cancels catastrophically for far, small spheres).
  const glm::dvec3 perpendicular = f - (b / a) * direction;
  const double discriminant = a * (r * r - glm::dot(perpendicular, perpendicular));
  if (discriminant < 0.0) return std::nullopt;
  const double q = -(b + std::copysign(std::sqrt(discriminant), b));
  double t0, t1;
  if (q == 0.0) {
    t0 = t1 = 0.0;  // tangent with the origin at the point of contact
  } else {
    t0 = (glm::dot(f, f) - r * r) / q;
    t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
  }
  if (t0 >= tmin && t0 <= tmax) return t0;
  if (t1 >= tmin && t1 <= tmax) return t1;
  return std::nullopt;
}

std::optional<double> intersect_disk(const Disk& disk, const glm::dvec3& origin,
                                     const glm::dvec3& direction, double tmin, double tmax) {
  const glm::dvec3 n = disk.unit_normal();
  const glm::dvec3 c(disk.center);
  const double denominator = glm::dot(direction, n);
  if (denominator == 0.0) return std::nullopt;
  const double t = glm::dot(c - origin, n) / denominator;
  if (!(t >= tmin && t <= tmax)) return std::nullopt;
  const glm::dvec3 d = origin + t * direction - c;
  // The in-plane distance (the normal component is rounding noise).
  const glm::dvec3 in_plane = d - glm::dot(d, n) * n;
  const double r = disk.radius;
  if (glm::dot(in_plane, in_plane) > r * r) return std::nullopt;
  return t;
}

std::optional<RectangleIntersection> intersect_rectangle(const Rectangle& rectangle,
                                                         const glm::dvec3& origin,
                                                         const glm::dvec3& direction,
                                                         double tmin, double tmax) {
  const glm::dvec3 c(rectangle.corner), e1(rectangle.edge1), e2(rectangle.edge2);
  const glm::dvec3 n = glm::cross(e1, e2);
  const double denominator = glm::dot(direction, n);
  if (denominator == 0.0) return std::nullopt;
  const double t = glm::dot(c - origin, n) / denominator;
  if (!(t >= tmin && t <= tmax)) return std::nullopt;
  const glm::dvec3 p = origin + t * direction - c;
  const double n2 = glm::dot(n, n);
  const double u = glm::dot(glm::cross(p, e2), n) / n2;
  const double v = glm::dot(glm::cross(e1, p), n) / n2;
  if (u < 0.0 || u > 1.0 || v < 0.0 || v > 1.0) return std::nullopt;
  return RectangleIntersection{t, u, v};
}

namespace {
SurfaceHit hit_from_point(const SurfacePoint& point, float t, glm::vec2 uv,
                          const glm::vec3& dpdu) {
  SurfaceHit hit;
  hit.t = t;
  hit.position = point.position;
  hit.geometric_normal = point.normal;
  hit.shading_normal = point.normal;
  hit.tangent = Frame::from_normal_tangent(point.normal, dpdu).tangent;
  hit.uv = uv;
  hit.position_error = point.position_error;
  return hit;
}
}  // namespace

namespace {
// The hit distance in double: the float t handed back through Embree has lost
// up to half an ULP of t, which for a small shape far from the ray origin is
// a visible fraction of the shape. Recompute the same root (the nearest one
// at or after tmin) and keep it if it is the root t was rounded from.
template <class Intersect>
double refined_t(Intersect&& intersect, const Ray& ray, float t) {
  const std::optional<double> exact = intersect(glm::dvec3(ray.origin), glm::dvec3(ray.direction),
                                                static_cast<double>(ray.tmin));
  const double tf = t;
  if (exact && std::abs(*exact - tf) <= 1e-5 * std::abs(tf) + 1e-30) return *exact;
  return tf;
}
}  // namespace

SurfaceHit sphere_hit(const Sphere& sphere, const Ray& ray, float t) {
  const double td = refined_t(
      [&](const glm::dvec3& o, const glm::dvec3& d, double tmin) {
        return intersect_sphere(sphere, o, d, tmin, std::numeric_limits<double>::infinity());
      },
      ray, t);
  const glm::dvec3 p = glm::dvec3(ray.origin) + td * glm::dvec3(ray.direction);
  glm::dvec3 d = p - glm::dvec3(sphere.center);
  if (!(glm::dot(d, d) > 0.0)) d = -glm::dvec3(ray.direction);  // cannot happen for r > 0
  const SurfacePoint point = sphere_point(sphere, d);
  const glm::dvec3 n = glm::normalize(d);
  double phi = std::atan2(n.y, n.x);
  if (phi < 0.0) phi += 2.0 * std::numbers::pi;
  const double theta = std::acos(std::clamp(n.z, -1.0, 1.0));
  const glm::vec2 uv(static_cast<float>(phi / (2.0 * std::numbers::pi)),
                     static_cast<float>(theta / std::numbers::pi));
  // dp/du is along (-y, x, 0); zero at the poles, where the frame falls back.
  const glm::vec3 dpdu(static_cast<float>(-n.y), static_cast<float>(n.x), 0.0f);
  return hit_from_point(point, t, uv, dpdu);
}

SurfaceHit disk_hit(const Disk& disk, const Ray& ray, float t) {
  const double td = refined_t(
      [&](const glm::dvec3& o, const glm::dvec3& d, double tmin) {
        return intersect_disk(disk, o, d, tmin, std::numeric_limits<double>::infinity());
      },
      ray, t);
  const glm::dvec3 p = glm::dvec3(ray.origin) + td * glm::dvec3(ray.direction);
  const SurfacePoint point = disk_point(disk, p);
  const Frame frame = Frame::from_normal(point.normal);
  const glm::dvec3 local = glm::dvec3(point.position) - glm::dvec3(disk.center);
  const double r = disk.radius;
  const glm::vec2 uv(static_cast<float>(0.5 + 0.5 * glm::dot(local, glm::dvec3(frame.tangent)) / r),
                     static_cast<float>(0.5 + 0.5 * glm::dot(local, glm::dvec3(frame.bitangent)) / r));
  return hit_from_point(point, t, uv, frame.tangent);
}

void rectangle_hit(const PreparedRectangle& rectangle, float t, float u, float v, SurfaceHit& hit) {
  // Embree's (u, v) can leave [0, 1] by a rounding error for rays through an
  // edge; the point reported must lie on the rectangle, or a ray spawned
  // from a box corner could start just outside the neighbouring face.
  u = std::clamp(u, 0.0f, 1.0f);
  v = std::clamp(v, 0.0f, 1.0f);
  const SurfacePoint point = rectangle_point(rectangle, u, v);
  hit.t = t;
  hit.position = point.position;
  hit.geometric_normal = point.normal;
  hit.shading_normal = point.normal;
  hit.tangent = rectangle.tangent;
  hit.uv = glm::vec2(u, v);
  hit.position_error = point.position_error;
}

SurfaceHit rectangle_hit(const PreparedRectangle& rectangle, float t, float u, float v) {
  SurfaceHit hit;
  rectangle_hit(rectangle, t, u, v, hit);
  return hit;
}

SurfaceHit rectangle_hit(const Rectangle& rectangle, float t, float u, float v) {
  return rectangle_hit(prepare_rectangle(rectangle), t, u, v);
}

void triangle_hit(const TriangleMesh& mesh, const PreparedTriangle& prepared, std::size_t triangle, float t, float b1,
                  float b2, SurfaceHit& hit) {
  // Keep the barycentrics inside the triangle (see rectangle_hit).
  b1 = std::max(b1, 0.0f);
  b2 = std::max(b2, 0.0f);
  if (b1 + b2 > 1.0f) {
    const float sum = b1 + b2;
    b1 /= sum;
    b2 = 1.0f - b1;
  }
  const SurfacePoint point = triangle_point(mesh, triangle, b1, b2, prepared.geometric_normal);
  const std::uint32_t i0 = mesh.indices[3 * triangle];
  const std::uint32_t i1 = mesh.indices[3 * triangle + 1];
  const std::uint32_t i2 = mesh.indices[3 * triangle + 2];
  const float b0 = 1.0f - b1 - b2;

  hit.t = t;
  hit.position = point.position;
  hit.geometric_normal = point.normal;
  hit.position_error = point.position_error;
  hit.primitive_index = static_cast<std::uint32_t>(triangle);

  if (mesh.normals.empty()) {
    // Flat shading: the triangle's own frame, built once (prepared_triangle.h).
    hit.shading_normal = prepared.shading_normal;
    hit.tangent = prepared.tangent;
  } else {
    const glm::vec3 ns = b0 * mesh.normals[i0] + b1 * mesh.normals[i1] + b2 * mesh.normals[i2];
    hit.shading_normal = usable_shading_normal(ns, point.normal);
    hit.tangent = Frame::from_normal_tangent(hit.shading_normal, prepared.tangent).tangent;
  }
  // Without uvs, (u, v) = (b1, b2).
  hit.uv = mesh.uvs.empty() ? glm::vec2(b1, b2) : b0 * mesh.uvs[i0] + b1 * mesh.uvs[i1] + b2 * mesh.uvs[i2];
}

SurfaceHit triangle_hit(const TriangleMesh& mesh, const PreparedTriangle& prepared, std::size_t triangle,
                        float t, float b1, float b2) {
  SurfaceHit hit;
  triangle_hit(mesh, prepared, triangle, t, b1, b2, hit);
  return hit;
}

SurfaceHit triangle_hit(const TriangleMesh& mesh, std::size_t triangle, float t, float b1,
                        float b2) {
  return triangle_hit(mesh, prepare_triangle(mesh, triangle), triangle, t, b1, b2);
}

}  // namespace candela
