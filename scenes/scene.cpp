#include "scenes/scene.h"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <numbers>
#include <stdexcept>

#include "lights/cie_overcast_sky.h"
#include "lights/directional_light.h"
#include "lights/spot_light.h"
#include "lights/uniform_environment.h"
#include "scenes/scene_error.h"

namespace candela {

std::unique_ptr<Scene> Scene::build(const SceneDescription& d, LightSelection selection) {
  std::unique_ptr<Scene> s(new Scene());
  s->geometry_ = std::make_unique<GeometryScene>();
  glm::vec3 lo(1e30f), hi(-1e30f);
  const auto grow = [&](const glm::vec3& p, float r) {
    lo = glm::min(lo, p - glm::vec3(r));
    hi = glm::max(hi, p + glm::vec3(r));
  };
  std::vector<std::uint32_t> shape_ids;
  for (const auto& shape : d.shapes) {
    try {
      std::uint32_t id = 0;
      if (const auto* r = std::get_if<Rectangle>(&shape.geometry)) {
        id = s->geometry_->add_rectangle(*r);
        grow(r->corner, 0), grow(r->corner + r->edge1 + r->edge2, 0), grow(r->corner + r->edge1, 0), grow(r->corner + r->edge2, 0);
      } else if (const auto* k = std::get_if<Disk>(&shape.geometry)) {
        id = s->geometry_->add_disk(*k);
        grow(k->center, k->radius);
      } else if (const auto* sp = std::get_if<Sphere>(&shape.geometry)) {
        id = s->geometry_->add_sphere(*sp);
        grow(sp->center, sp->radius);
      } else {
        const auto& m = std::get<TriangleMesh>(shape.geometry);
        for (const auto& p : m.positions) grow(p, 0);
        const std::size_t before = s->geometry_->warnings().size();
        id = s->geometry_->add_mesh(m);
        // Dropped (zero-area) triangles, named by the scene file and the shape's key.
        const auto& w = s->geometry_->warnings();
        for (std::size_t i = before; i < w.size(); ++i) s->warnings_.push_back(d.file + ": " + shape.key_path + ": " + w[i]);
      }
      shape_ids.push_back(id);
    } catch (const std::invalid_argument& e) {
      throw SceneError(d.file + ": " + shape.key_path + ": " + e.what());
    }
  }
  s->geometry_->commit();
  s->bindings_.resize(s->geometry_->shape_count());
  for (std::size_t i = 0; i < d.shapes.size(); ++i) {
    const auto& shape = d.shapes[i];
    ShapeBinding& b = s->bindings_[shape_ids[i]];
    if (!shape.material.empty()) {
      const auto& m = d.materials.at(shape.material);
      s->materials_.push_back(m);
      b.bsdf = m.get();
      b.lambert = dynamic_cast<const Lambert*>(m.get());
      s->has_specular_ = s->has_specular_ || m->is_specular();
      s->has_dispersion_ = s->has_dispersion_ || m->is_dispersive();
    }
    if (shape.textured_material) {
      s->textured_materials_.push_back(shape.textured_material);
      b.textured = shape.textured_material.get();
      b.lambert = nullptr;
      s->has_specular_ = s->has_specular_ || shape.textured_material->may_be_specular();
    }
    if (shape.emission_texture) {
      const auto* mesh = std::get_if<TriangleMesh>(&shape.geometry);
      if (!mesh) throw SceneError(d.file + ": " + shape.key_path + ": an emission texture needs a triangle mesh");
      s->area_lights_.push_back(std::make_unique<AreaLight>(s->geometry_.get(), shape_ids[i], *mesh,
                                                            shape.emission_texture, shape.two_sided));
      b.emitter = s->area_lights_.back().get();
      s->lights_.push_back(b.emitter);
    } else if (shape.emission) {
      s->area_lights_.push_back(
          std::make_unique<AreaLight>(s->geometry_.get(), shape_ids[i], *shape.emission, shape.two_sided));
      b.emitter = s->area_lights_.back().get();
      s->lights_.push_back(b.emitter);
    }
  }
  if (!d.shapes.empty()) {
    const glm::vec3 m = glm::max(glm::abs(lo), glm::abs(hi));
    s->coordinate_magnitude_ = std::max({m.x, m.y, m.z});
    s->bounds_min_ = lo;
    s->bounds_max_ = hi;
  }
  const glm::vec3 centre = d.shapes.empty() ? glm::vec3(0.0f) : 0.5f * (lo + hi);
  const float radius = d.shapes.empty() ? 1.0f : std::max(1e-3f, 0.5f * glm::length(hi - lo));
  s->bounding_centre_ = centre;
  s->bounding_radius_ = radius;
  for (const auto& l : d.lights) {
    if (l.kind == LightDescription::Kind::point) {
      s->point_lights_.push_back(std::make_unique<PointLight>(l.position, l.spectrum));
      s->lights_.push_back(s->point_lights_.back().get());
    } else if (l.kind == LightDescription::Kind::spot || l.kind == LightDescription::Kind::directional) {
      constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
      try {
        if (l.kind == LightDescription::Kind::spot)
          s->other_lights_.push_back(std::make_unique<SpotLight>(l.position, l.direction, l.cone_angle_deg * kRadiansPerDegree,
                                                                 l.falloff_start_deg * kRadiansPerDegree, l.spectrum));
        else {
          auto sun = std::make_unique<DirectionalLight>(l.direction, l.spectrum,
                                                        l.angular_diameter_deg * kRadiansPerDegree, centre, radius);
          // A sun with an angular diameter is a disk at infinity that escaped rays see.
          if (!sun->is_delta()) s->infinite_lights_.push_back(sun.get());
          s->other_lights_.push_back(std::move(sun));
        }
      } catch (const std::invalid_argument& e) {
        throw SceneError(d.file + ": " + l.key_path + ": " + e.what());
      }
      s->lights_.push_back(s->other_lights_.back().get());
    } else if (l.kind == LightDescription::Kind::goniometric) {
      s->shared_lights_.push_back(l.prebuilt);
      s->lights_.push_back(l.prebuilt.get());
    } else {
      std::unique_ptr<const InfiniteLight> infinite;
      try {
        if (l.kind == LightDescription::Kind::overcast_sky)
          infinite = std::make_unique<CieOvercastSky>(Luminance{l.zenith_luminance}, l.spectrum, centre, radius, l.up);
        else
          infinite = std::make_unique<UniformEnvironment>(l.spectrum, centre, radius);
      } catch (const std::invalid_argument& e) {
        throw SceneError(d.file + ": " + l.key_path + ": " + e.what());
      }
      s->infinite_lights_.push_back(infinite.get());
      s->lights_.push_back(infinite.get());
      s->other_lights_.push_back(std::move(infinite));
    }
  }
  s->sampler_ = LightSampler(s->lights_, selection);
  s->emission_sampler_ = LightSampler(s->lights_, LightSelection::power);
  switch (d.render.wavelengths) {
    case WavelengthStrategy::uniform: s->wavelengths_ = WavelengthDistribution::uniform(); break;
    case WavelengthStrategy::visible: s->wavelengths_ = WavelengthDistribution::visible(); break;
    case WavelengthStrategy::adaptive: {
      std::vector<WavelengthEmitter> emitters;
      for (const Light* l : s->lights_) emitters.push_back({l->emission_spectrum(), l->radiant_power(), l->describe()});
      s->wavelengths_ = WavelengthDistribution::adapted(emitters);
      break;
    }
  }
  s->warnings_.insert(s->warnings_.begin(), d.warnings.begin(), d.warnings.end());
  return s;
}

std::size_t Scene::light_index(const Light* light) const {
  return static_cast<std::size_t>(std::find(lights_.begin(), lights_.end(), light) - lights_.begin());
}

}  // namespace candela
