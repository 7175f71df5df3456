#pragma once
// The progress line of work whose fraction done is known (a render's passes, the false-colour illuminance's
// rounds): "\r<what> 42.0 %  3.1 s elapsed, ETA 4.3 s" on stderr, for RenderControl::progress on a terminal.

#include <cstdio>
#include <functional>
#include <string>

namespace candela {

inline std::function<void(double, double)> fraction_progress(std::string what) {
  return [what = std::move(what)](double done, double seconds) {
    const double eta = done > 0 ? seconds * (1.0 - done) / done : 0.0;
    std::fprintf(stderr, "\r%s %5.1f %%  %6.1f s elapsed, ETA %6.1f s", what.c_str(), 100.0 * done, seconds, eta);
    std::fflush(stderr);
  };
}

}  // namespace candela
