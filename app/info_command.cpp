#include "app/info_command.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/integrator_options.h"
#include "candela/default_scene.h"
#include "lights/eulumdat_file.h"
#include "lights/goniometric_light.h"
#include "lights/ies_file.h"
#include "lights/photometric_file_error.h"
#include "lights/photometric_flux_check.h"
#include "scenes/scene.h"
#include "scenes/gltf_default_scene.h"
#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

struct InfoOptions {
  std::string scene;
  bool json = false;
};

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool is_photometric_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".ies" || ext == ".ldt";
}

nlohmann::json flux_check_json(const std::optional<PhotometricFluxCheck>& c) {
  if (!c) return nullptr;
  return {{"stated_lm", c->stated_lm},          {"stated_basis", c->stated_basis},
          {"table_lm", c->table_lm},            {"difference_percent", c->difference_percent},
          {"differs", c->differs()},            {"summary", c->summary()}};
}

nlohmann::json table_json(const CandelaTable& t) {
  return {{"c_planes", t.c_angles().size()},
          {"gamma_angles", t.gamma_angles().size()},
          {"gamma_range_deg", {t.gamma_angles().front(), t.gamma_angles().back()}},
          {"peak_cd", t.max_intensity()},
          {"luminous_flux_lm", t.luminous_flux()}};
}

// `candela info FILE.ies|FILE.ldt`: what the file states and what its table integrates to.
nlohmann::json describe_photometric_file(const std::string& path) {
  nlohmann::json j;
  j["file"] = path;
  nlohmann::json warnings = nlohmann::json::array();
  std::optional<PhotometricFluxCheck> check;
  if (lower_extension(path) == ".ies") {
    const IesFile f = read_ies_file(path);
    j["format"] = std::string("IES ") + to_string(f.version);
    j["photometric_type"] = f.photometric_type;
    j["photometric_type_name"] = f.photometric_type_name();
    nlohmann::json keywords = nlohmann::json::object();
    for (const IesKeyword& k : f.keywords)
      if (!keywords.contains(k.key)) keywords[k.key] = k.value;
    j["keywords"] = keywords;
    j["issue_date"] = f.keyword("ISSUEDATE") ? nlohmann::json(*f.keyword("ISSUEDATE")) : nlohmann::json(nullptr);
    if (const auto g = f.file_generation_type()) j["file_generation_type"] = {{"code", f.second_factor}, {"meaning", *g}};
    if (f.version == IesVersion::lm_63_2019 && !f.keyword("ISSUEDATE"))
      warnings.push_back(path + ": an LM-63-2019 file should have an [ISSUEDATE] keyword; it has none");
    j["lamps"] = f.lamp_count;
    j["lumens_per_lamp"] = f.lumens_per_lamp;
    j["absolute_photometry"] = f.absolute_photometry();
    j["candela_multiplier"] = f.candela_multiplier;
    j["ballast_factor"] = f.ballast_factor;
    j["input_watts"] = f.input_watts;
    j["angles"] = {{"vertical", f.vertical_angles.size()}, {"horizontal", f.horizontal_angles.size()}};
    if (f.photometric_type == 1) j["symmetry"] = to_string(f.symmetry);
    if (f.tilt)
      j["tilt"] = {{"source", f.tilt->source},
                   {"lamp_to_luminaire_geometry", f.tilt->lamp_to_luminaire_geometry},
                   {"geometry", lamp_to_luminaire_geometry_name(f.tilt->lamp_to_luminaire_geometry)},
                   {"angles_deg", f.tilt->angles},
                   {"factors", f.tilt->factors}};
    else
      j["tilt"] = nullptr;
    j["table"] = table_json(f.table());
    check = flux_check(f);
  } else {
    const EulumdatFile f = read_eulumdat_file(path);
    j["format"] = "EULUMDAT";
    j["luminaire"] = f.luminaire_name;
    j["symmetry"] = to_string(f.symmetry());
    j["light_output_ratio_percent"] = f.light_output_ratio;
    nlohmann::json sets = nlohmann::json::array();
    for (const EulumdatLampSet& s : f.lamp_sets) sets.push_back({{"lamps", s.lamp_count}, {"total_flux_lm", s.total_flux}});
    j["lamp_sets"] = sets;
    j["table"] = table_json(f.table());
    check = flux_check(f);
  }
  j["flux_check"] = flux_check_json(check);
  if (check && check->differs()) warnings.push_back(check->warning());
  j["warnings"] = warnings;
  return j;
}

void print_photometric_text(const nlohmann::json& j) {
  std::cout << "file       " << j["file"].get<std::string>() << "\n";
  std::cout << "format     " << j["format"].get<std::string>() << "\n";
  if (j.contains("photometric_type"))
    std::cout << "photometry " << j["photometric_type_name"].get<std::string>() << " (photometric type "
              << j["photometric_type"].get<int>() << ")\n";
  if (j.contains("symmetry")) std::cout << "symmetry   " << j["symmetry"].get<std::string>() << "\n";
  if (j.contains("keywords"))
    for (const auto& [k, v] : j["keywords"].items()) std::cout << "  [" << k << "] " << v.get<std::string>() << "\n";
  if (j.contains("file_generation_type"))
    std::cout << "file generation type " << std::fixed << std::setprecision(5)
              << j["file_generation_type"]["code"].get<double>() << std::defaultfloat << std::setprecision(6) << ": "
              << j["file_generation_type"]["meaning"].get<std::string>() << "\n";
  if (j.contains("tilt") && !j["tilt"].is_null()) {
    const auto& t = j["tilt"];
    std::cout << "tilt       " << t["source"].get<std::string>() << ": " << t["geometry"].get<std::string>() << ", "
              << t["angles_deg"].size() << " angles " << t["angles_deg"].front().get<double>() << ".."
              << t["angles_deg"].back().get<double>() << " degrees\n";
  }
  const auto& t = j["table"];
  std::cout << "table      " << t["c_planes"].get<std::size_t>() << " C planes x " << t["gamma_angles"].get<std::size_t>()
            << " gamma angles, peak " << t["peak_cd"].get<double>() << " cd, integral "
            << t["luminous_flux_lm"].get<double>() << " lm\n";
  if (j["flux_check"].is_null())
    std::cout << "flux       no stated flux to compare (absolute photometry)\n";
  else
    std::cout << "flux       " << j["flux_check"]["summary"].get<std::string>() << "\n";
  for (const auto& w : j["warnings"]) std::cout << "warning: " << w.get<std::string>() << "\n";
}

// The flux check of a scene light read from a photometric file, if any.
std::optional<PhotometricFluxCheck> light_flux_check(const Light& l) {
  const auto* g = dynamic_cast<const GoniometricLight*>(&l);
  if (!g || !is_photometric_file(g->source())) return std::nullopt;
  if (lower_extension(g->source()) == ".ies") return flux_check(read_ies_file(g->source()));
  return flux_check(read_eulumdat_file(g->source()));
}

const char* shape_kind(const ShapeDescription& s) {
  if (std::holds_alternative<Rectangle>(s.geometry)) return "rectangle";
  if (std::holds_alternative<Disk>(s.geometry)) return "disk";
  if (std::holds_alternative<Sphere>(s.geometry)) return "sphere";
  return "mesh";
}

nlohmann::json describe(const SceneDescription& d, const Scene& scene) {
  nlohmann::json j;
  j["scene"] = d.file;
  std::map<std::string, int> shapes;
  double emitting_area = 0.0;
  std::size_t triangles = 0;
  for (const auto& s : d.shapes) {
    ++shapes[shape_kind(s)];
    if (const auto* m = std::get_if<TriangleMesh>(&s.geometry)) triangles += m->triangle_count();
    if (s.emission) emitting_area += std::visit([](const auto& g) { return g.area(); }, s.geometry);
  }
  j["shapes"] = shapes;
  j["triangles"] = triangles;
  j["emitting_area_m2"] = emitting_area;
  nlohmann::json mats = nlohmann::json::object();
  for (const auto& [name, bsdf] : d.materials) mats[name] = bsdf->describe();
  j["materials"] = mats;
  nlohmann::json lights = nlohmann::json::array();
  nlohmann::json warnings = scene.warnings();
  double total_flux = 0.0;
  for (const Light* l : scene.lights()) {
    const double flux = l->luminous_flux().value;
    total_flux += flux;
    nlohmann::json lj{{"light", l->describe()}, {"luminous_flux_lm", flux}, {"delta", l->is_delta()},
                      {"selection_probability", scene.light_sampler().probability(scene.light_index(l))}};
    if (const auto check = light_flux_check(*l)) {
      lj["flux_check"] = flux_check_json(check);
      if (check->differs()) warnings.push_back(check->warning());
    }
    lights.push_back(lj);
  }
  j["lights"] = lights;
  j["total_luminous_flux_lm"] = total_flux;
  j["has_specular_surfaces"] = scene.has_specular();
  j["has_dispersive_materials"] = scene.has_dispersion();
  if (!d.camera)
    j["camera"] = nullptr;
  else if (d.camera->orthographic)
    j["camera"] = {{"resolution", {d.camera->width, d.camera->height}}, {"projection", "orthographic"},
                   {"view_height_m", d.camera->view_height}};
  else
    j["camera"] = {{"resolution", {d.camera->width, d.camera->height}}, {"projection", "perspective"},
                   {"fov_deg", d.camera->fov_deg}};
  if (d.camera) {
    j["camera"]["near_m"] = d.camera->clip_near;
    j["camera"]["far_m"] = std::isfinite(d.camera->clip_far) ? nlohmann::json(d.camera->clip_far) : nlohmann::json(nullptr);
  }
  j["render"] = {{"spp", d.render.spp}, {"max_depth", d.render.max_depth}, {"seed", d.render.seed}, {"sampler", d.render.sampler},
                 {"wavelengths", to_string(d.render.wavelengths)}};
  const WavelengthDistribution& wl = scene.wavelengths();
  nlohmann::json wavelengths{{"strategy", to_string(wl.strategy())},
                             {"requested", to_string(wl.requested())},
                             {"visible_share", wl.visible_share()},
                             {"bins", wl.bins()},
                             {"description", wl.describe()}};
  if (wl.strategy() == WavelengthStrategy::adaptive) wavelengths["light_shares"] = wl.emitter_shares();
  j["wavelengths"] = wavelengths;
  nlohmann::json builds = nlohmann::json::array(), skips = nlohmann::json::array();
  builds.push_back("Embree scene (" + std::to_string(d.shapes.size()) + " shapes)");
  builds.push_back("light sampler over " + std::to_string(scene.lights().size()) + " lights, power-proportional");
  builds.push_back("wavelength distribution " + wl.describe());
  if (d.camera) {
    const CameraDescription& c = *d.camera;
    std::ostringstream text;
    text << "film " << c.width << "x" << c.height << ", ";
    if (c.orthographic)
      text << "orthographic camera, a view " << c.view_height << " m high";
    else
      text << "perspective camera, vertical field of view " << c.fov_deg << " degrees";
    if (c.clip_near > 0.0f || std::isfinite(c.clip_far)) {
      text << ", clipped to " << c.clip_near << " .. ";
      if (std::isfinite(c.clip_far)) text << c.clip_far;
      else text << "infinity";
      text << " m along the view";
    }
    builds.push_back(text.str());
  }
  else skips.push_back("image (the scene has no camera)");
  if (!scene.has_specular()) skips.push_back("caustic paths: no specular surface");
  if (!scene.has_dispersion()) skips.push_back("wavelength-dependent paths: no dispersive material");
  else builds.push_back("hero-wavelength paths: a dispersive material terminates the secondary wavelengths");
  j["builds"] = builds;
  j["skips"] = skips;
  j["warnings"] = warnings;
  // Choices made for the user (a glTF's camera, a default camera or environment), by output attribute.
  j["defaults"] = nlohmann::json::object();
  for (const auto& s : d.defaults) j["defaults"][s.attribute] = s.text;
  // What render and measure would run by default (the scene's render.integrator, else auto), and why.
  PathTracerSettings path;
  path.max_depth = d.render.max_depth;
  const IntegratorSettings settings = resolve_integrator_settings({}, d, path);
  const IntegratorPlan plan = plan_integrator(scene, settings);
  j["integrator"] = integrator_json(*make_integrator(scene, settings, plan), plan);
  return j;
}

void print_text(const nlohmann::json& j) {
  std::cout << "scene      " << j["scene"].get<std::string>() << "\n";
  std::cout << "shapes    ";
  for (const auto& [k, v] : j["shapes"].items()) std::cout << " " << v.get<int>() << " " << k;
  std::cout << " (" << j["triangles"].get<std::size_t>() << " triangles)\n";
  std::cout << "materials\n";
  for (const auto& [k, v] : j["materials"].items()) std::cout << "  " << k << ": " << v.get<std::string>() << "\n";
  std::cout << "lights\n";
  for (const auto& l : j["lights"])
  {
    std::cout << "  " << l["light"].get<std::string>() << ": " << l["luminous_flux_lm"].get<double>() << " lm\n";
    if (l.contains("flux_check")) std::cout << "    " << l["flux_check"]["summary"].get<std::string>() << "\n";
  }
  std::cout << "total luminous flux " << j["total_luminous_flux_lm"].get<double>() << " lm\n";
  std::cout << "specular surfaces   " << (j["has_specular_surfaces"].get<bool>() ? "yes" : "no") << "\n";
  std::cout << "dispersion          " << (j["has_dispersive_materials"].get<bool>() ? "yes" : "no") << "\n";
  std::cout << "builds\n";
  for (const auto& b : j["builds"]) std::cout << "  " << b.get<std::string>() << "\n";
  std::cout << "skips\n";
  for (const auto& s : j["skips"]) std::cout << "  " << s.get<std::string>() << "\n";
  const auto& in = j["integrator"];
  std::cout << "integrator " << in["name"].get<std::string>() << ": " << in["reason"].get<std::string>() << "\n";
  for (const auto& [k, v] : in["parameters"].items())
    std::cout << "  " << k << " " << (v.is_string() ? v.get<std::string>() : v.dump()) << "\n";
  if (in.contains("caustic_map")) std::cout << "  caustic map: " << in["caustic_map"].get<std::string>() << "\n";
  if (in.contains("global_map")) std::cout << "  global map: " << in["global_map"].get<std::string>() << "\n";
  std::cout << "  error bars: " << in["error_meaning"].get<std::string>() << "\n";
  for (const auto& w : j["warnings"]) std::cout << "warning: " << w.get<std::string>() << "\n";
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Print what a scene uses and what the renderer builds or skips for it, or what an IES/EULUMDAT file states");
  cmd->add_option("scene", opt->scene,
                  "Scene file (JSON), glTF model (.gltf, .glb) or photometric file (.ies, .ldt); default: the built-in "
                  "Cornell box");
  cmd->add_flag("--json", opt->json, "Print a JSON object");
  cmd->callback([opt, &exit_code] {
    try {
      if (is_photometric_file(opt->scene)) {
        const nlohmann::json j = describe_photometric_file(opt->scene);
        if (opt->json) std::cout << j.dump(2) << "\n";
        else print_photometric_text(j);
        exit_code = 0;
        return;
      }
      const SceneDescription d =
          opt->scene.empty() ? parse_scene(kDefaultSceneJson, kDefaultSceneName) : load_scene_or_gltf(opt->scene);
      for (const auto& s : d.defaults) std::cerr << "candela info: " << s.text << "\n";
      const auto scene = Scene::build(d);
      const nlohmann::json j = describe(d, *scene);
      if (opt->json) std::cout << j.dump(2) << "\n";
      else print_text(j);
      exit_code = 0;
    } catch (const SceneError& e) {
      std::cerr << "candela info: " << e.what() << "\n";
      exit_code = 2;
    } catch (const PhotometricFileError& e) {
      std::cerr << "candela info: " << e.what() << "\n";
      exit_code = 2;
    } catch (const std::exception& e) {
      std::cerr << "candela info: " << e.what() << "\n";
      exit_code = 1;
    }
  });
}

}  // namespace candela
