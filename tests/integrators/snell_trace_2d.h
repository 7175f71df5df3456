#pragma once
// A 2-D Snell trace through a prism's cross-section, independent of the
// renderer: the tests compare where the renderer puts dispersed light with it
// (prism_dispersion_test.cpp for the path tracer, photon_caustic_test.cpp for
// the caustic photon map). Double precision; the plane is (x, z), the prism's
// faces are perpendicular to it.

#include <cmath>
#include <optional>

namespace candela::test {

struct Vec2 {
  double x, z;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.z + b.z}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.z - b.z}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.z}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.z * b.z; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.z - a.z * b.x; }

// Refraction of unit d at a surface with unit normal nrm facing against d,
// eta = n_incident / n_transmitted; nullopt on total internal reflection.
inline std::optional<Vec2> refract(Vec2 d, Vec2 nrm, double eta) {
  const double c = -dot(d, nrm);
  const double k = 1.0 - eta * eta * (1.0 - c * c);
  if (k < 0.0) return std::nullopt;
  return eta * d + (eta * c - std::sqrt(k)) * nrm;
}

struct Ray2 {
  Vec2 o, d;
};

// The cosines of incidence at the two faces a ray passed (for Fresnel weights).
struct PrismCosines {
  double entry = 0.0, exit = 0.0;
};

// The ray o + t d through the triangle tri (x, z), refracted in and out with
// index n; nullopt when it misses the triangle or is totally reflected.
inline std::optional<Ray2> through_prism(const Vec2 tri[3], Ray2 r, double n, PrismCosines* cosines = nullptr) {
  int skip = -1;
  for (int pass = 0; pass < 2; ++pass) {
    double best_t = 1e30;
    int best = -1;
    for (int k = 0; k < 3; ++k) {
      if (k == skip) continue;
      const Vec2 a = tri[k], e = tri[(k + 1) % 3] - tri[k];
      const double den = cross(r.d, e);
      if (std::abs(den) < 1e-15) continue;
      const double t = cross(a - r.o, e) / den;
      const double u = cross(a - r.o, r.d) / den;
      if (t > 1e-9 && u >= 0.0 && u <= 1.0 && t < best_t) best_t = t, best = k;
    }
    if (best < 0) return std::nullopt;
    const Vec2 e = tri[(best + 1) % 3] - tri[best];
    Vec2 nrm{e.z / std::hypot(e.x, e.z), -e.x / std::hypot(e.x, e.z)};
    if (dot(nrm, r.d) > 0.0) nrm = -1.0 * nrm;
    if (cosines) (pass == 0 ? cosines->entry : cosines->exit) = -dot(r.d, nrm);
    r.o = r.o + best_t * r.d;
    const auto refracted = refract(r.d, nrm, pass == 0 ? 1.0 / n : n);
    if (!refracted) return std::nullopt;
    r.d = *refracted;
    skip = best;
  }
  return r;
}

}  // namespace candela::test
