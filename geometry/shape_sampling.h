#pragma once
// Sampling points on shapes for area lights, with exact densities.
//
//  * Area measure (sample_area): uniform by area on rectangles, disks
//    (Shirley & Chiu's concentric mapping, 1997), triangles (uniform
//    barycentrics, b0 = 1 - sqrt(u0)), whole meshes (triangle chosen in
//    proportion to area, then uniform: pdf 1 / total area) and whole spheres.
//  * Solid-angle measure seen from a reference point (sample_solid_angle):
//    spheres sample the cone of directions they subtend uniformly when the
//    point is outside, and fall back to area sampling when it is inside; the
//    planar shapes and meshes sample by area and convert with
//    area_to_solid_angle_pdf.
//  * pdf_solid_angle(shape, ref, point, normal) is the density the matching
//    solid-angle sampler has for the point (the first hit of the ray from ref),
//    for multiple importance sampling.
//
// Rectangles also come prepared (prepared_rectangle.h: normal, area and
// vertex magnitudes computed once), which is what GeometryScene uses; the
// results are the same as from the plain Rectangle.
//
// Samplers return nullopt when the density would be infinite (reference point
// on the sample, or seeing it edge-on); pdf functions then return 0.

#include <cstddef>
#include <cstdint>
#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/disk.h"
#include "geometry/mesh_area_distribution.h"
#include "geometry/prepared_rectangle.h"
#include "geometry/rectangle.h"
#include "geometry/sphere.h"
#include "geometry/triangle_mesh.h"

namespace candela {

struct AreaSample {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // unit, the shape's orientation
  float pdf_area = 0.0f;               // per m^2
  float position_error = 0.0f;         // as SurfaceHit::position_error
  std::uint32_t primitive_index = 0;   // triangle for meshes
};

struct ShapeSample {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // unit, the shape's orientation
  float pdf_solid_angle = 0.0f;        // per steradian, seen from the reference point
  float position_error = 0.0f;
  std::uint32_t primitive_index = 0;
};

// Warps of the unit square; u in [0, 1)^2.
glm::vec2 sample_concentric_disk(glm::vec2 u);      // unit disk, uniform
glm::vec3 sample_uniform_triangle(glm::vec2 u);     // barycentrics (b0, b1, b2), uniform
glm::vec3 sample_uniform_sphere(glm::vec2 u);       // unit sphere, uniform

// pdf_area * distance^2 / |cos| at the point p with unit normal n seen from
// ref; 0 when the point is seen edge-on or coincides with ref.
float area_to_solid_angle_pdf(float pdf_area, const glm::vec3& ref, const glm::vec3& p,
                              const glm::vec3& n);

AreaSample sample_area(const Rectangle& rectangle, glm::vec2 u);
AreaSample sample_area(const PreparedRectangle& rectangle, glm::vec2 u);
AreaSample sample_area(const Disk& disk, glm::vec2 u);
AreaSample sample_area(const Sphere& sphere, glm::vec2 u);
// One triangle of a mesh (pdf 1 / that triangle's area).
AreaSample sample_triangle(const TriangleMesh& mesh, std::size_t triangle, glm::vec2 u);
// The whole mesh; distribution must have been built from this mesh.
AreaSample sample_area(const TriangleMesh& mesh, const MeshAreaDistribution& distribution,
                       glm::vec2 u);

std::optional<ShapeSample> sample_solid_angle(const Rectangle& rectangle, const glm::vec3& ref,
                                              glm::vec2 u);
std::optional<ShapeSample> sample_solid_angle(const PreparedRectangle& rectangle, const glm::vec3& ref,
                                              glm::vec2 u);
std::optional<ShapeSample> sample_solid_angle(const Disk& disk, const glm::vec3& ref, glm::vec2 u);
std::optional<ShapeSample> sample_solid_angle(const Sphere& sphere, const glm::vec3& ref,
                                              glm::vec2 u);
std::optional<ShapeSample> sample_solid_angle(const TriangleMesh& mesh,
                                              const MeshAreaDistribution& distribution,
                                              const glm::vec3& ref, glm::vec2 u);

float pdf_solid_angle(const Rectangle& rectangle, const glm::vec3& ref, const glm::vec3& point,
                      const glm::vec3& normal);
float pdf_solid_angle(const PreparedRectangle& rectangle, const glm::vec3& ref, const glm::vec3& point,
                      const glm::vec3& normal);
float pdf_solid_angle(const Disk& disk, const glm::vec3& ref, const glm::vec3& point,
                      const glm::vec3& normal);
float pdf_solid_angle(const Sphere& sphere, const glm::vec3& ref, const glm::vec3& point,
                      const glm::vec3& normal);
float pdf_solid_angle(const TriangleMesh& mesh, const MeshAreaDistribution& distribution,
                      const glm::vec3& ref, const glm::vec3& point, const glm::vec3& normal);

// Solid angle subtended by a sphere from an outside point, 2 pi (1 - cos theta_max),
// evaluated without cancellation; 4 pi from inside.
double sphere_solid_angle(const Sphere& sphere, const glm::vec3& ref);

}  // namespace candela
