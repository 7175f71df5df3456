#pragma once
// Direction sampling on the unit hemisphere around +z, with exact pdfs.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/shape_sampling.h"  // sample_concentric_disk, sample_uniform_sphere

namespace candela {

// Cosine-weighted hemisphere (Malley's method): pdf = cos(theta) / pi.
glm::vec3 sample_cosine_hemisphere(const glm::vec2& u);
float cosine_hemisphere_pdf(float cos_theta);

// Uniform hemisphere: pdf = 1 / (2 pi).
glm::vec3 sample_uniform_hemisphere(const glm::vec2& u);
float uniform_hemisphere_pdf();

// Uniform sphere (sample_uniform_sphere in geometry/shape_sampling.h): pdf = 1 / (4 pi).
float uniform_sphere_pdf();

}  // namespace candela
