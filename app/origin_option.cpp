#include "app/origin_option.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "formulation/input_error.h"

namespace rescueplan::app {
namespace {

std::optional<double> whole_number(const std::string& s) {
  if (s.empty() || s.front() == ' ') return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno != 0 || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::optional<GeoOrigin> parse_origin_option(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const auto comma = text.find(',');
  const auto lat = comma == std::string::npos ? std::nullopt : whole_number(text.substr(0, comma));
  const auto lon = comma == std::string::npos ? std::nullopt : whole_number(text.substr(comma + 1));
  if (!lat || !lon)
    throw InputError("--origin " + quote_input(text) + ": expected LAT,LON in degrees (WGS84), e.g. 52.52,13.405");
  if (*lat < -90.0 || *lat > 90.0) throw InputError("--origin: latitude " + text.substr(0, comma) + " is outside [-90, 90]");
  if (*lon < -180.0 || *lon > 180.0)
    throw InputError("--origin: longitude " + text.substr(comma + 1) + " is outside [-180, 180]");
  return GeoOrigin{*lat, *lon};
}

}  // namespace rescueplan::app
