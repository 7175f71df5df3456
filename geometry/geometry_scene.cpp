#include "geometry/geometry_scene.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "geometry/float_rounding.h"
#include "geometry/mesh_area_distribution.h"
#include "geometry/prepared_rectangle.h"
#include "geometry/prepared_triangle.h"
#include "geometry/shape_intersection.h"

namespace candela {

namespace {

const char* embree_error_name(RTCError error) {
  switch (error) {
    case RTC_ERROR_NONE: return "none";
    case RTC_ERROR_UNKNOWN: return "unknown";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unrecognised";
}

void check_embree(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE) {
    throw std::runtime_error(std::string("GeometryScene: Embree error (") +
                             embree_error_name(error) + ") in " + what);
  }
}

// --- Embree user geometry: spheres and disks -------------------------------

void outward_bounds(RTCBounds* b, const glm::dvec3& lo, const glm::dvec3& hi) {
  // Rounding to float may move a bound inward; one more step makes it safe.
  b->lower_x = next_float_down(static_cast<float>(lo.x));
  b->lower_y = next_float_down(static_cast<float>(lo.y));
  b->lower_z = next_float_down(static_cast<float>(lo.z));
  b->upper_x = next_float_up(static_cast<float>(hi.x));
  b->upper_y = next_float_up(static_cast<float>(hi.y));
  b->upper_z = next_float_up(static_cast<float>(hi.z));
}

void shape_bounds(const Sphere& s, RTCBounds* b) {
  const glm::dvec3 c(s.center);
  const double r = s.radius;
  outward_bounds(b, c - r, c + r);
}

void shape_bounds(const Disk& d, RTCBounds* b) {
  const glm::dvec3 c(d.center);
  const glm::dvec3 n = d.unit_normal();
  const double r = d.radius;
  // Half-extent along axis i of a disk of radius r: r sqrt(1 - n_i^2), padded
  // for the rounding of n.
  const glm::dvec3 extent = r * glm::sqrt(glm::max(glm::dvec3(0.0), 1.0 - n * n)) + 1e-9 * r;
  outward_bounds(b, c - extent, c + extent);
}

std::optional<double> exact_intersection(const Sphere& s, const glm::dvec3& o, const glm::dvec3& d,
                                         double tmin, double tmax) {
  return intersect_sphere(s, o, d, tmin, tmax);
}
std::optional<double> exact_intersection(const Disk& s, const glm::dvec3& o, const glm::dvec3& d,
                                         double tmin, double tmax) {
  return intersect_disk(s, o, d, tmin, tmax);
}

glm::dvec3 normal_at(const Sphere& s, const glm::dvec3& p) { return p - glm::dvec3(s.center); }
glm::dvec3 normal_at(const Disk& s, const glm::dvec3&) { return s.unit_normal(); }

template <class S>
void bounds_callback(const RTCBoundsFunctionArguments* args) {
  shape_bounds(*static_cast<const S*>(args->geometryUserPtr), args->bounds_o);
}

template <class S>
void intersect_callback(const RTCIntersectFunctionNArguments* args) {
  const S& shape = *static_cast<const S*>(args->geometryUserPtr);
  const unsigned n = args->N;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, n);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, n);
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    const glm::dvec3 o(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i));
    const glm::dvec3 d(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i));
    const float tnear = RTCRayN_tnear(ray, n, i);
    float& tfar = RTCRayN_tfar(ray, n, i);
    const std::optional<double> t = exact_intersection(shape, o, d, tnear, tfar);
    if (!t) continue;
    const float tf = static_cast<float>(*t);
    if (tf < tnear || tf > tfar) continue;
    tfar = tf;
    const glm::vec3 ng(normal_at(shape, o + *t * d));
    RTCHitN_Ng_x(hit, n, i) = ng.x;
    RTCHitN_Ng_y(hit, n, i) = ng.y;
    RTCHitN_Ng_z(hit, n, i) = ng.z;
    RTCHitN_u(hit, n, i) = 0.0f;
    RTCHitN_v(hit, n, i) = 0.0f;
    RTCHitN_primID(hit, n, i) = args->primID;
    RTCHitN_geomID(hit, n, i) = args->geomID;
    RTCHitN_instID(hit, n, i, 0) = args->context->instID[0];
  }
}

template <class S>
void occluded_callback(const RTCOccludedFunctionNArguments* args) {
  const S& shape = *static_cast<const S*>(args->geometryUserPtr);
  const unsigned n = args->N;
  RTCRayN* ray = args->ray;
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    const glm::dvec3 o(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i));
    const glm::dvec3 d(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i));
    const float tnear = RTCRayN_tnear(ray, n, i);
    float& tfar = RTCRayN_tfar(ray, n, i);
    const std::optional<double> t = exact_intersection(shape, o, d, tnear, tfar);
    if (!t) continue;
    const float tf = static_cast<float>(*t);
    if (tf < tnear || tf > tfar) continue;
    tfar = -std::numeric_limits<float>::infinity();  // Embree's "occluded"
  }
}

// Owns one reference to an Embree geometry.
struct GeometryReleaser {
  void operator()(RTCGeometry g) const { rtcReleaseGeometry(g); }
};
using GeometryHandle = std::unique_ptr<std::remove_pointer_t<RTCGeometry>, GeometryReleaser>;

GeometryHandle new_geometry(RTCDevice device, RTCGeometryType type) {
  GeometryHandle g(rtcNewGeometry(device, type));
  check_embree(device, "rtcNewGeometry");
  if (!g) throw std::runtime_error("GeometryScene: rtcNewGeometry returned null");
  return g;
}

struct Entry {
  Shape shape;
  std::vector<std::uint32_t> source_triangle;  // meshes: input index of each kept triangle
  MeshAreaDistribution distribution;           // meshes: built at commit
  double area = 0.0;
  // What every hit (and light sample) on the shape shares, built at commit:
  PreparedRectangle rectangle;                 // rectangles
  std::vector<PreparedTriangle> triangles;     // meshes: one per kept triangle
};

Entry entry_of(Shape shape, std::vector<std::uint32_t> source_triangle = {}) {
  Entry e;
  e.shape = std::move(shape);
  e.source_triangle = std::move(source_triangle);
  return e;
}

}  // namespace

struct GeometryScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Entry> entries;
  std::vector<std::string> warnings;
  bool committed = false;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  std::uint32_t add(Entry entry) {
    if (committed) throw std::logic_error("GeometryScene: cannot add shapes after commit()");
    if (entries.size() >= std::numeric_limits<std::uint32_t>::max() - 1) {
      throw std::length_error("GeometryScene: too many shapes");
    }
    entry.area = candela::shape_area(entry.shape);
    entries.push_back(std::move(entry));
    return static_cast<std::uint32_t>(entries.size() - 1);
  }

  void require_committed(const char* what) const {
    if (!committed) {
      throw std::logic_error(std::string("GeometryScene::") + what + " before commit()");
    }
  }
  const Entry& entry(std::uint32_t index) const {
    if (index >= entries.size()) {
      std::ostringstream msg;
      msg << "GeometryScene: shape index " << index << " out of range (" << entries.size()
          << " shapes)";
      throw std::out_of_range(msg.str());
    }
    return entries[index];
  }

  GeometryHandle make_geometry(Entry& e);
};

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "vertex buffers are copied as float3");

GeometryHandle GeometryScene::Impl::make_geometry(Entry& e) {
  if (auto* r = std::get_if<Rectangle>(&e.shape)) {
    GeometryHandle g = new_geometry(device, RTC_GEOMETRY_TYPE_QUAD);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g.get(), RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4));
    auto* q = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g.get(), RTC_BUFFER_TYPE_INDEX, 0,
                                                             RTC_FORMAT_UINT4, 4 * sizeof(unsigned), 1));
    check_embree(device, "creating a rectangle");
    // Vertices in float exactly as a neighbour sharing the edge computes them.
    const glm::vec3 corners[4] = {r->corner, r->corner + r->edge1, r->corner + r->edge1 + r->edge2,
                                  r->corner + r->edge2};
    std::memcpy(v, corners, sizeof(corners));
    for (unsigned k = 0; k < 4; ++k) q[k] = k;
    e.rectangle = prepare_rectangle(*r);
    return g;
  }
  if (auto* m = std::get_if<TriangleMesh>(&e.shape)) {
    GeometryHandle g = new_geometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m->positions.size()));
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m->triangle_count()));
    check_embree(device, "creating a triangle mesh");
    std::memcpy(v, m->positions.data(), m->positions.size() * sizeof(glm::vec3));
    std::memcpy(t, m->indices.data(), m->indices.size() * sizeof(std::uint32_t));
    e.distribution = MeshAreaDistribution(*m);
    e.triangles = prepare_triangles(*m);
    return g;
  }
  GeometryHandle g = new_geometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(g.get(), 1);
  if (auto* s = std::get_if<Sphere>(&e.shape)) {
    rtcSetGeometryUserData(g.get(), s);
    rtcSetGeometryBoundsFunction(g.get(), bounds_callback<Sphere>, nullptr);
    rtcSetGeometryIntersectFunction(g.get(), intersect_callback<Sphere>);
    rtcSetGeometryOccludedFunction(g.get(), occluded_callback<Sphere>);
  } else {
    auto* d = std::get_if<Disk>(&e.shape);
    rtcSetGeometryUserData(g.get(), d);
    rtcSetGeometryBoundsFunction(g.get(), bounds_callback<Disk>, nullptr);
    rtcSetGeometryIntersectFunction(g.get(), intersect_callback<Disk>);
    rtcSetGeometryOccludedFunction(g.get(), occluded_callback<Disk>);
  }
  check_embree(device, "creating user geometry");
  return g;
}

GeometryScene::GeometryScene(const std::string& embree_config) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice(embree_config.empty() ? nullptr : embree_config.c_str());
  if (!impl_->device) {
    throw std::runtime_error(std::string("GeometryScene: rtcNewDevice failed (") +
                             embree_error_name(rtcGetDeviceError(nullptr)) + ")");
  }
  impl_->scene = rtcNewScene(impl_->device);
  check_embree(impl_->device, "rtcNewScene");
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  check_embree(impl_->device, "setting scene flags");
}

GeometryScene::~GeometryScene() = default;
GeometryScene::GeometryScene(GeometryScene&&) noexcept = default;
GeometryScene& GeometryScene::operator=(GeometryScene&&) noexcept = default;

std::uint32_t GeometryScene::add_rectangle(const Rectangle& rectangle) {
  rectangle.validate();
  return impl_->add(entry_of(rectangle));
}

std::uint32_t GeometryScene::add_disk(const Disk& disk) {
  disk.validate();
  return impl_->add(entry_of(disk));
}

std::uint32_t GeometryScene::add_sphere(const Sphere& sphere) {
  sphere.validate();
  return impl_->add(entry_of(sphere));
}

std::uint32_t GeometryScene::add_mesh(TriangleMesh mesh) {
  if (impl_->committed) throw std::logic_error("GeometryScene: cannot add shapes after commit()");
  mesh.validate();
  const std::size_t input_triangles = mesh.triangle_count();
  if (input_triangles == 0) throw std::invalid_argument("TriangleMesh: the mesh has no triangles");
  CleanedMesh cleaned = drop_degenerate_triangles(std::move(mesh));
  if (cleaned.mesh.triangle_count() == 0) {
    throw std::invalid_argument("TriangleMesh: all " + std::to_string(input_triangles) +
                                " triangles are degenerate (zero area)");
  }
  const std::uint32_t index =
      impl_->add(entry_of(std::move(cleaned.mesh), std::move(cleaned.source_triangle)));
  for (const std::string& w : cleaned.warnings) {
    impl_->warnings.push_back("shape " + std::to_string(index) + " (triangle mesh): " + w);
  }
  return index;
}

void GeometryScene::commit() {
  Impl& s = *impl_;
  if (s.committed) throw std::logic_error("GeometryScene: commit() called twice");
  // Entries no longer move from here on, so user data pointers stay valid.
  for (std::size_t i = 0; i < s.entries.size(); ++i) {
    const auto id = static_cast<unsigned>(i);
    GeometryHandle g = s.make_geometry(s.entries[i]);
    rtcCommitGeometry(g.get());
    rtcAttachGeometryByID(s.scene, g.get(), id);  // the scene keeps its own reference
    check_embree(s.device, "attaching geometry");
  }
  rtcCommitScene(s.scene);
  check_embree(s.device, "rtcCommitScene");
  s.committed = true;
}

bool GeometryScene::committed() const { return impl_->committed; }

std::optional<SurfaceHit> GeometryScene::intersect(const Ray& ray) const {
  const Impl& s = *impl_;
  s.require_committed("intersect");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = ray.origin.x;
  rh.ray.org_y = ray.origin.y;
  rh.ray.org_z = ray.origin.z;
  rh.ray.tnear = ray.tmin;
  rh.ray.dir_x = ray.direction.x;
  rh.ray.dir_y = ray.direction.y;
  rh.ray.dir_z = ray.direction.z;
  rh.ray.time = 0.0f;
  rh.ray.tfar = ray.tmax;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(s.scene, &context, &rh);
  // One optional, returned by name (so built in the caller's storage), with the hit written into it.
  std::optional<SurfaceHit> result;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return result;

  const Entry& e = s.entries[rh.hit.geomID];
  const float t = rh.ray.tfar;
  SurfaceHit& hit = result.emplace();
  if (std::holds_alternative<Rectangle>(e.shape)) {
    rectangle_hit(e.rectangle, t, rh.hit.u, rh.hit.v, hit);
  } else if (const auto* m = std::get_if<TriangleMesh>(&e.shape)) {
    triangle_hit(*m, e.triangles[rh.hit.primID], rh.hit.primID, t, rh.hit.u, rh.hit.v, hit);
    hit.primitive_index = e.source_triangle[rh.hit.primID];
  } else if (const auto* sp = std::get_if<Sphere>(&e.shape)) {
    hit = sphere_hit(*sp, ray, t);
  } else {
    hit = disk_hit(std::get<Disk>(e.shape), ray, t);
  }
  hit.shape_index = rh.hit.geomID;
  return result;
}

bool GeometryScene::occluded(const Ray& ray) const { return occluded(ray, ray.tmax); }

bool GeometryScene::occluded(const Ray& ray, float tmax) const {
  const Impl& s = *impl_;
  s.require_committed("occluded");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r;
  r.org_x = ray.origin.x;
  r.org_y = ray.origin.y;
  r.org_z = ray.origin.z;
  r.tnear = ray.tmin;
  r.dir_x = ray.direction.x;
  r.dir_y = ray.direction.y;
  r.dir_z = ray.direction.z;
  r.time = 0.0f;
  r.tfar = tmax;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  rtcOccluded1(s.scene, &context, &r);
  return r.tfar == -std::numeric_limits<float>::infinity();
}

std::size_t GeometryScene::shape_count() const { return impl_->entries.size(); }

const Shape& GeometryScene::shape(std::uint32_t shape_index) const {
  return impl_->entry(shape_index).shape;
}

double GeometryScene::shape_area(std::uint32_t shape_index) const {
  return impl_->entry(shape_index).area;
}

std::optional<ShapeSample> GeometryScene::sample_shape(std::uint32_t shape_index,
                                                       const glm::vec3& ref, glm::vec2 u) const {
  impl_->require_committed("sample_shape");
  const Entry& e = impl_->entry(shape_index);
  return std::visit(
      [&](const auto& shape) -> std::optional<ShapeSample> {
        if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, TriangleMesh>) {
          std::optional<ShapeSample> s = sample_solid_angle(shape, e.distribution, ref, u);
          if (s) s->primitive_index = e.source_triangle[s->primitive_index];
          return s;
        } else if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, Rectangle>) {
          return sample_solid_angle(e.rectangle, ref, u);
        } else {
          return sample_solid_angle(shape, ref, u);
        }
      },
      e.shape);
}

AreaSample GeometryScene::sample_shape_area(std::uint32_t shape_index, glm::vec2 u) const {
  impl_->require_committed("sample_shape_area");
  const Entry& e = impl_->entry(shape_index);
  return std::visit(
      [&](const auto& shape) -> AreaSample {
        if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, TriangleMesh>) {
          AreaSample s = sample_area(shape, e.distribution, u);
          s.primitive_index = e.source_triangle[s.primitive_index];
          return s;
        } else if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, Rectangle>) {
          return sample_area(e.rectangle, u);
        } else {
          return sample_area(shape, u);
        }
      },
      e.shape);
}

float GeometryScene::shape_pdf(std::uint32_t shape_index, const glm::vec3& ref,
                               const glm::vec3& point, const glm::vec3& normal) const {
  impl_->require_committed("shape_pdf");
  const Entry& e = impl_->entry(shape_index);
  return std::visit(
      [&](const auto& shape) -> float {
        if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, TriangleMesh>) {
          return pdf_solid_angle(shape, e.distribution, ref, point, normal);
        } else if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, Rectangle>) {
          return pdf_solid_angle(e.rectangle, ref, point, normal);
        } else {
          return pdf_solid_angle(shape, ref, point, normal);
        }
      },
      e.shape);
}

const std::vector<std::string>& GeometryScene::warnings() const { return impl_->warnings; }

RTCScene GeometryScene::embree_scene() const { return impl_->committed ? impl_->scene : nullptr; }

RTCDevice GeometryScene::embree_device() const { return impl_->device; }

}  // namespace candela
