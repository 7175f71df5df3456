#include "geometry/shape_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "geometry/frame.h"
#include "geometry/octant_sincos.h"
#include "geometry/surface_point.h"

namespace candela {

namespace {
constexpr double kPi = std::numbers::pi;

AreaSample area_sample(const SurfacePoint& point, double pdf_area, std::uint32_t primitive = 0) {
  AreaSample s;
  s.position = point.position;
  s.normal = point.normal;
  s.pdf_area = static_cast<float>(pdf_area);
  s.position_error = point.position_error;
  s.primitive_index = primitive;
  return s;
}

std::optional<ShapeSample> to_solid_angle(const AreaSample& a, const glm::vec3& ref) {
  const float pdf = area_to_solid_angle_pdf(a.pdf_area, ref, a.position, a.normal);
  if (!(pdf > 0.0f) || !std::isfinite(pdf)) return std::nullopt;
  ShapeSample s;
  s.position = a.position;
  s.normal = a.normal;
  s.pdf_solid_angle = pdf;
  s.position_error = a.position_error;
  s.primitive_index = a.primitive_index;
  return s;
}

// Geometry of a sphere seen from ref: unit axis toward the center, and
// sin^2 and 1 - cos of the half-angle of the cone it subtends.
struct Cone {
  glm::dvec3 axis;
  double distance;
  double sin2_max;
  double one_minus_cos_max;
};
std::optional<Cone> visible_cone(const Sphere& sphere, const glm::vec3& ref) {
  const glm::dvec3 to_center = glm::dvec3(sphere.center) - glm::dvec3(ref);
  const double d2 = glm::dot(to_center, to_center);
  const double r = sphere.radius;
  // A point on the sphere (a path vertex on its surface) is a float rounding of the exact point: up to
  // sqrt(3) / 2 ulp of its largest coordinate off the surface, outside as often as inside. Seen from outside, the
  // cone would reach 90 degrees and its "nearer point" would be ref itself, so the far side (all that such a point
  // sees) would never be sampled although pdf_solid_angle claims it: emission of an enclosing sphere seen from its
  // own wall was lost (a closed emissive sphere of reflectance 0.5 read 1.84 instead of 2). Points within 4 float
  // epsilons of the largest coordinate of the surface are on it and take area sampling, as inside points do.
  const double magnitude = std::max({std::abs(static_cast<double>(sphere.center.x)),
                                     std::abs(static_cast<double>(sphere.center.y)),
                                     std::abs(static_cast<double>(sphere.center.z))}) + r;
  const double on_surface = r + 4.0 * static_cast<double>(std::numeric_limits<float>::epsilon()) * magnitude;
  if (d2 <= on_surface * on_surface) return std::nullopt;  // inside or on the sphere
  Cone cone;
  cone.distance = std::sqrt(d2);
  cone.axis = to_center / cone.distance;
  cone.sin2_max = r * r / d2;
  const double cos_max = std::sqrt(std::max(0.0, 1.0 - cone.sin2_max));
  cone.one_minus_cos_max = cone.sin2_max / (1.0 + cos_max);
  return cone;
}
}  // namespace

glm::vec2 sample_concentric_disk(glm::vec2 u) {
  const float a = 2.0f * u.x - 1.0f;
  const float b = 2.0f * u.y - 1.0f;
  if (a == 0.0f && b == 0.0f) return {0.0f, 0.0f};
  // Shirley & Chiu map the square of half-side r (the larger of |a|, |b|) to
  // the circle of radius r, at the angle phi = pi/4 (b/a) when |a| > |b|,
  // else phi = pi/2 - pi/4 (a/b). With theta = pi/4 times the smaller
  // coordinate over the larger (in [-pi/4, pi/4]), the point is
  // r (cos theta, sin theta), respectively r (sin theta, cos theta): one
  // octant sine and cosine (octant_sincos.h) and no branch on the data.
  constexpr float kQuarterPi = std::numbers::pi_v<float> / 4.0f;
  const bool x_major = std::abs(a) > std::abs(b);
  const float r = x_major ? a : b;
  const float theta = kQuarterPi * ((x_major ? b : a) / r);
  const SinCos sc = octant_sincos(theta);
  const float c = r * sc.cos, s = r * sc.sin;
  return {x_major ? c : s, x_major ? s : c};
}

glm::vec3 sample_uniform_triangle(glm::vec2 u) {
  const float s = std::sqrt(u.x);
  const float b0 = 1.0f - s;
  const float b1 = u.y * s;
  return {b0, b1, 1.0f - b0 - b1};
}

glm::vec3 sample_uniform_sphere(glm::vec2 u) {
  const float z = 1.0f - 2.0f * u.x;
  const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  const float phi = 2.0f * std::numbers::pi_v<float> * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

float area_to_solid_angle_pdf(float pdf_area, const glm::vec3& ref, const glm::vec3& p,
                              const glm::vec3& n) {
  const glm::dvec3 d = glm::dvec3(ref) - glm::dvec3(p);
  const double dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0)) return 0.0f;
  const double cos_abs = std::abs(glm::dot(glm::dvec3(n), d)) / std::sqrt(dist2);
  if (!(cos_abs > 0.0)) return 0.0f;
  const double pdf = static_cast<double>(pdf_area) * dist2 / cos_abs;
  return std::isfinite(pdf) ? static_cast<float>(pdf) : 0.0f;
}

AreaSample sample_area(const PreparedRectangle& rectangle, glm::vec2 u) {
  return area_sample(rectangle_point(rectangle, u.x, u.y), rectangle.pdf_area);  // float -> double -> float: exact
}

AreaSample sample_area(const Rectangle& rectangle, glm::vec2 u) {
  return sample_area(prepare_rectangle(rectangle), u);
}

AreaSample sample_area(const Disk& disk, glm::vec2 u) {
  const glm::vec2 q = sample_concentric_disk(u);
  const Frame frame = Frame::from_normal(glm::vec3(disk.unit_normal()));
  const double r = disk.radius;
  const glm::dvec3 p = glm::dvec3(disk.center) + r * static_cast<double>(q.x) * glm::dvec3(frame.tangent) +
                       r * static_cast<double>(q.y) * glm::dvec3(frame.bitangent);
  return area_sample(disk_point(disk, p), 1.0 / disk.area());
}

AreaSample sample_area(const Sphere& sphere, glm::vec2 u) {
  return area_sample(sphere_point(sphere, glm::dvec3(sample_uniform_sphere(u))),
                     1.0 / sphere.area());
}

AreaSample sample_triangle(const TriangleMesh& mesh, std::size_t triangle, glm::vec2 u) {
  const glm::vec3 b = sample_uniform_triangle(u);
  return area_sample(triangle_point(mesh, triangle, b.y, b.z), 1.0 / mesh.triangle_area(triangle),
                     static_cast<std::uint32_t>(triangle));
}

AreaSample sample_area(const TriangleMesh& mesh, const MeshAreaDistribution& distribution,
                       glm::vec2 u) {
  const MeshAreaDistribution::Choice choice = distribution.sample(u.x);
  AreaSample s = sample_triangle(mesh, choice.triangle, {choice.remapped_u, u.y});
  // Area-proportional choice times uniform within: uniform over the mesh.
  s.pdf_area = static_cast<float>(1.0 / distribution.total_area());
  return s;
}

std::optional<ShapeSample> sample_solid_angle(const PreparedRectangle& rectangle, const glm::vec3& ref,
                                              glm::vec2 u) {
  // to_solid_angle(sample_area(rectangle, u), ref) without the intermediate AreaSample.
  const SurfacePoint point = rectangle_point(rectangle, u.x, u.y);
  const float pdf = area_to_solid_angle_pdf(rectangle.pdf_area, ref, point.position, point.normal);
  if (!(pdf > 0.0f) || !std::isfinite(pdf)) return std::nullopt;
  ShapeSample s;
  s.position = point.position;
  s.normal = point.normal;
  s.pdf_solid_angle = pdf;
  s.position_error = point.position_error;
  return s;
}

std::optional<ShapeSample> sample_solid_angle(const Rectangle& rectangle, const glm::vec3& ref,
                                              glm::vec2 u) {
  return sample_solid_angle(prepare_rectangle(rectangle), ref, u);
}

std::optional<ShapeSample> sample_solid_angle(const Disk& disk, const glm::vec3& ref, glm::vec2 u) {
  return to_solid_angle(sample_area(disk, u), ref);
}

std::optional<ShapeSample> sample_solid_angle(const TriangleMesh& mesh,
                                              const MeshAreaDistribution& distribution,
                                              const glm::vec3& ref, glm::vec2 u) {
  return to_solid_angle(sample_area(mesh, distribution, u), ref);
}

std::optional<ShapeSample> sample_solid_angle(const Sphere& sphere, const glm::vec3& ref,
                                              glm::vec2 u) {
  const std::optional<Cone> cone = visible_cone(sphere, ref);
  if (!cone) return to_solid_angle(sample_area(sphere, u), ref);

  // Direction at angle theta from the axis, 1 - cos theta uniform in
  // [0, 1 - cos theta_max]; all in terms of 1 - cos to keep small cones exact.
  const double one_minus_cos = static_cast<double>(u.x) * cone->one_minus_cos_max;
  const double cos_theta = 1.0 - one_minus_cos;
  const double sin2_theta = one_minus_cos * (2.0 - one_minus_cos);
  // The nearer point of the sphere along that direction, as the angle alpha
  // at the center between (ref - center) and (point - center): from the law
  // of sines in the triangle ref-center-point,
  //   cos alpha = (d / r) sin^2 theta + cos theta sqrt(1 - (d / r)^2 sin^2 theta).
  const double r = sphere.radius;
  const double ratio2 = std::min(1.0, sin2_theta / cone->sin2_max);  // (d/r)^2 sin^2 theta
  const double cos_alpha = sin2_theta * cone->distance / r + cos_theta * std::sqrt(1.0 - ratio2);
  const double sin_alpha = std::sqrt(std::max(0.0, 1.0 - cos_alpha * cos_alpha));
  const double phi = 2.0 * kPi * static_cast<double>(u.y);

  glm::dvec3 t, b;
  orthonormal_basis(cone->axis, t, b);
  const glm::dvec3 n =
      sin_alpha * (std::cos(phi) * t + std::sin(phi) * b) - cos_alpha * cone->axis;
  const SurfacePoint point = sphere_point(sphere, n);

  ShapeSample s;
  s.position = point.position;
  s.normal = point.normal;
  s.pdf_solid_angle = static_cast<float>(1.0 / (2.0 * kPi * cone->one_minus_cos_max));
  s.position_error = point.position_error;
  if (!std::isfinite(s.pdf_solid_angle)) return std::nullopt;
  return s;
}

float pdf_solid_angle(const PreparedRectangle& rectangle, const glm::vec3& ref, const glm::vec3& point,
                      const glm::vec3& normal) {
  return area_to_solid_angle_pdf(rectangle.pdf_area, ref, point, normal);
}

float pdf_solid_angle(const Rectangle& rectangle, const glm::vec3& ref, const glm::vec3& point,
                      const glm::vec3& normal) {
  return pdf_solid_angle(prepare_rectangle(rectangle), ref, point, normal);
}

float pdf_solid_angle(const Disk& disk, const glm::vec3& ref, const glm::vec3& point,
                      const glm::vec3& normal) {
  return area_to_solid_angle_pdf(static_cast<float>(1.0 / disk.area()), ref, point, normal);
}

float pdf_solid_angle(const TriangleMesh&, const MeshAreaDistribution& distribution,
                      const glm::vec3& ref, const glm::vec3& point, const glm::vec3& normal) {
  return area_to_solid_angle_pdf(static_cast<float>(1.0 / distribution.total_area()), ref, point,
                                 normal);
}

float pdf_solid_angle(const Sphere& sphere, const glm::vec3& ref, const glm::vec3& point,
                      const glm::vec3& normal) {
  const std::optional<Cone> cone = visible_cone(sphere, ref);
  if (!cone) {
    return area_to_solid_angle_pdf(static_cast<float>(1.0 / sphere.area()), ref, point, normal);
  }
  const float pdf = static_cast<float>(1.0 / (2.0 * kPi * cone->one_minus_cos_max));
  return std::isfinite(pdf) ? pdf : 0.0f;
}

double sphere_solid_angle(const Sphere& sphere, const glm::vec3& ref) {
  const std::optional<Cone> cone = visible_cone(sphere, ref);
  return cone ? 2.0 * kPi * cone->one_minus_cos_max : 4.0 * kPi;
}

}  // namespace candela
