#include "interchange/kml_import.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include "formulation/atomic_file.h"
#include "formulation/input_error.h"

namespace rescueplan::interchange {
namespace {

using nlohmann::json;

[[noreturn]] void refuse(const std::string& source, const std::string& where, const std::string& problem) {
  throw InputError(source + ": " + where + ": " + problem);
}

struct DocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};

bool named(const xmlNode* n, const char* name) {
  return n && n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

const xmlNode* child(const xmlNode* n, const char* name) {
  for (const xmlNode* c = n ? n->children : nullptr; c; c = c->next)
    if (named(c, name)) return c;
  return nullptr;
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::string content(const xmlNode* n) {
  if (!n) return {};
  xmlChar* c = xmlNodeGetContent(n);
  std::string s = c ? reinterpret_cast<const char*>(c) : "";
  xmlFree(c);
  return trimmed(s);
}

std::string attribute(const xmlNode* n, const char* name) {
  xmlChar* a = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  std::string s = a ? reinterpret_cast<const char*>(a) : "";
  xmlFree(a);
  return s;
}

json typed_value(const std::string& key, const std::string& text) {
  if (key == "id" || key == "role" || key == "blocks" || key == "name") return text;
  if (!text.empty()) {
    errno = 0;
    char* end = nullptr;
    const double d = std::strtod(text.c_str(), &end);
    if (end == text.c_str() + text.size() && errno == 0 && std::isfinite(d)) return d;
    if (text.front() == '[' || text.front() == '{') {
      json parsed = json::parse(text, nullptr, false);
      if (!parsed.is_discarded()) return parsed;
    }
  }
  return text;
}

// "lon,lat[,alt] lon,lat[,alt] ..." (KML 2.2, kml:coordinates).
std::vector<LatLon> coordinates(const xmlNode* n, const std::string& source, const std::string& where) {
  if (!n) refuse(source, where, "no <coordinates>");
  std::istringstream tuples(content(n));
  std::vector<LatLon> out;
  std::string tuple;
  while (tuples >> tuple) {
    double v[3] = {0, 0, 0};
    int count = 0;
    std::size_t start = 0;
    while (start <= tuple.size() && count < 4) {
      const std::size_t comma = std::min(tuple.find(',', start), tuple.size());
      const std::string part = tuple.substr(start, comma - start);
      char* end = nullptr;
      const double d = std::strtod(part.c_str(), &end);
      if (part.empty() || end != part.c_str() + part.size() || count == 3)
        refuse(source, where, "expected \"longitude,latitude[,altitude]\", got " + quote_input(tuple));
      v[count++] = d;
      start = comma + 1;
    }
    if (count < 2) refuse(source, where, "expected \"longitude,latitude[,altitude]\", got " + quote_input(tuple));
    out.push_back({v[1], v[0]});
  }
  return out;
}

void collect_placemarks(const xmlNode* n, std::vector<const xmlNode*>& out) {
  for (const xmlNode* c = n; c; c = c->next) {
    if (named(c, "Placemark"))
      out.push_back(c);
    else if (c->type == XML_ELEMENT_NODE)
      collect_placemarks(c->children, out);
  }
}

// The first geometry of a Placemark, looking into a MultiGeometry.
const xmlNode* geometry_of(const xmlNode* placemark) {
  for (const xmlNode* c = placemark->children; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    for (const char* g : {"Point", "Polygon", "LineString", "LinearRing", "Model", "Track"})
      if (named(c, g)) return c;
    if (named(c, "MultiGeometry")) return c;
  }
  return nullptr;
}

GeoFeature read_placemark(const xmlNode* p, std::size_t k, const std::string& source) {
  GeoFeature f;
  f.where = fmt::format("Placemark[{}]", k);
  f.properties_where = f.where + ".ExtendedData";
  if (const xmlNode* extended = child(p, "ExtendedData")) {
    for (const xmlNode* c = extended->children; c; c = c->next) {
      if (named(c, "Data")) {
        const std::string key = attribute(c, "name");
        if (key.empty()) refuse(source, f.properties_where, "a <Data> without a name attribute");
        if (f.properties.contains(key)) refuse(source, f.properties_where + "." + key, "given twice");
        f.properties[key] = typed_value(key, content(child(c, "value")));
      } else if (named(c, "SchemaData")) {
        for (const xmlNode* s = c->children; s; s = s->next) {
          if (!named(s, "SimpleData")) continue;
          const std::string key = attribute(s, "name");
          if (key.empty()) refuse(source, f.properties_where, "a <SimpleData> without a name attribute");
          if (f.properties.contains(key)) refuse(source, f.properties_where + "." + key, "given twice");
          f.properties[key] = typed_value(key, content(s));
        }
      }
    }
  }
  if (const xmlNode* name = child(p, "name"); name && !f.properties.contains("name")) f.properties["name"] = content(name);
  const xmlNode* g = geometry_of(p);
  f.geometry_type = g ? reinterpret_cast<const char*>(g->name) : "none";
  if (named(g, "Point")) {
    f.shape = GeoShape::point;
    f.points = coordinates(child(g, "coordinates"), source, f.where + ".Point.coordinates");
    if (f.points.size() != 1)
      refuse(source, f.where + ".Point.coordinates", fmt::format("expected one position, got {}", f.points.size()));
  } else if (named(g, "Polygon")) {
    f.shape = GeoShape::polygon;
    const xmlNode* ring = child(child(g, "outerBoundaryIs"), "LinearRing");
    if (!ring) refuse(source, f.where + ".Polygon", "no <outerBoundaryIs><LinearRing>");
    f.points = coordinates(child(ring, "coordinates"), source, f.where + ".Polygon.outerBoundaryIs.coordinates");
  }
  return f;
}

}  // namespace

std::vector<GeoFeature> parse_kml_features(const std::string& text, const std::string& source) {
  // NONET: no fetch of anything a hostile file names; no NOENT: external entities stay unexpanded.
  std::unique_ptr<xmlDoc, DocFree> doc(xmlReadMemory(text.data(), static_cast<int>(text.size()), source.c_str(),
                                                     nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING));
  if (!doc) {
    const xmlError* e = xmlGetLastError();
    refuse(source, e ? fmt::format("line {}", e->line) : std::string("(document)"),
           "malformed XML" + (e && e->message ? ": " + shortened(trimmed(e->message)) : std::string()));
  }
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!named(root, "kml")) refuse(source, "(document)", "not KML: the root element is not <kml>");
  std::vector<const xmlNode*> placemarks;
  collect_placemarks(root->children, placemarks);
  std::vector<GeoFeature> features;
  for (std::size_t k = 0; k < placemarks.size(); ++k) features.push_back(read_placemark(placemarks[k], k, source));
  return features;
}

ImportedScenario import_kml(const std::filesystem::path& path, ImportOptions options) {
  if (options.default_name.empty()) options.default_name = path.stem().string();
  return scenario_from_features(parse_kml_features(read_file(path), path.string()), options, path.string());
}

}  // namespace rescueplan::interchange
