#pragma once
// The --origin lat,lon option of `import` and `export`.

#include <optional>
#include <string>

#include "formulation/instance.h"

namespace rescueplan::app {

// "52.52,13.405" -> the origin; empty -> none. Throws InputError naming --origin when it is not two finite
// numbers, a latitude in [-90, 90] and a longitude in [-180, 180].
std::optional<GeoOrigin> parse_origin_option(const std::string& text);

}  // namespace rescueplan::app
