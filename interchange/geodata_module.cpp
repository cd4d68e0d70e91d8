// The table of rescueplan-geodata.so.
#include "core/solver_module.h"
#include "interchange/geodata_module.h"

namespace rescueplan::interchange {
namespace {

const GeodataModule table{
    &detail::open_projection, &detail::close_projection, &detail::project_inverse, &detail::project_forward,
    &detail::wgs84_geodesic_m, &parse_kml_features,      &import_kml,
};

}  // namespace
}  // namespace rescueplan::interchange

RESCUEPLAN_MODULE_EXPORT_TABLE(rescueplan::interchange::table)
