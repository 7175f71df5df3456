#pragma once
// Direction sampling on the unit hemisphere around +z, with exact pdfs.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace candela {

// Concentric mapping of [0,1)^2 onto the unit disk (Shirley and Chiu 1997).
glm::vec2 sample_concentric_disk(const glm::vec2& u);

// Cosine-weighted hemisphere (Malley's method): pdf = cos(theta) / pi.
glm::vec3 sample_cosine_hemisphere(const glm::vec2& u);
float cosine_hemisphere_pdf(float cos_theta);

// Uniform hemisphere: pdf = 1 / (2 pi).
glm::vec3 sample_uniform_hemisphere(const glm::vec2& u);
float uniform_hemisphere_pdf();

// Uniform sphere: pdf = 1 / (4 pi).
glm::vec3 sample_uniform_sphere(const glm::vec2& u);
float uniform_sphere_pdf();

}  // namespace candela
