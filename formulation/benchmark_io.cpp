#include "formulation/benchmark_io.h"

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>

#include "formulation/atomic_file.h"
#include "formulation/input_error.h"

namespace rescueplan {
namespace {

struct Raw {
  std::map<std::string, std::string> header;
  std::vector<Point> coords;
  std::vector<Point> display;
  std::vector<double> demands;
  std::vector<double> weights;  // EDGE_WEIGHT_SECTION, flat
  int depot = 1;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

[[noreturn]] void fail(const std::string& source, const std::string& field, const std::string& problem) {
  throw InputError(source + ": " + field + ": " + problem);
}

std::size_t dimension(const Raw& raw, const std::string& source) {
  auto it = raw.header.find("DIMENSION");
  if (it == raw.header.end()) fail(source, "DIMENSION", "required field is missing");
  try {
    const long d = std::stol(it->second);
    if (d < 1 || d > 100000) fail(source, "DIMENSION", "must be between 1 and 100000");
    return static_cast<std::size_t>(d);
  } catch (const std::logic_error&) {
    fail(source, "DIMENSION", "not an integer: \"" + it->second + "\"");
  }
}

// Reads `count` numbers of a section from the token stream; node sections are "id value..." lines.
void read_node_section(std::istringstream& in, std::size_t n, int values, const std::string& section,
                       const std::string& source, std::vector<double>& out) {
  for (std::size_t i = 0; i < n; ++i) {
    long id = 0;
    if (!(in >> id)) fail(source, section, "expected " + std::to_string(n) + " entries, got " + std::to_string(i));
    if (id != static_cast<long>(i + 1)) fail(source, section, "node " + std::to_string(id) + " out of order");
    for (int v = 0; v < values; ++v) {
      double x = 0;
      if (!(in >> x) || !std::isfinite(x)) fail(source, section, "bad value for node " + std::to_string(id));
      out.push_back(x);
    }
  }
}

Raw parse(const std::string& text, const std::string& source) {
  Raw raw;
  std::istringstream lines(text);
  std::string line;
  std::string rest;  // everything after the first section keyword, read as tokens
  while (std::getline(lines, line)) {
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t.find("_SECTION") != std::string::npos || t == "EOF") {
      rest = t + "\n";
      std::ostringstream tail;
      tail << lines.rdbuf();
      rest += tail.str();
      break;
    }
    const auto colon = t.find(':');
    if (colon == std::string::npos) fail(source, "header", "expected \"KEY : VALUE\", got \"" + t + "\"");
    raw.header[trim(t.substr(0, colon))] = trim(t.substr(colon + 1));
  }
  const std::size_t n = dimension(raw, source);
  std::istringstream in(rest);
  std::string word;
  while (in >> word) {
    if (word == "EOF") break;
    std::vector<double> values;
    if (word == "NODE_COORD_SECTION") {
      read_node_section(in, n, 2, word, source, values);
      for (std::size_t i = 0; i < n; ++i) raw.coords.push_back({values[2 * i], values[2 * i + 1]});
    } else if (word == "DISPLAY_DATA_SECTION") {
      read_node_section(in, n, 2, word, source, values);
      for (std::size_t i = 0; i < n; ++i) raw.display.push_back({values[2 * i], values[2 * i + 1]});
    } else if (word == "DEMAND_SECTION") {
      read_node_section(in, n, 1, word, source, raw.demands);
    } else if (word == "DEPOT_SECTION") {
      long depot = 0;
      if (!(in >> depot) || depot < 1 || depot > static_cast<long>(n)) fail(source, word, "bad depot node");
      raw.depot = static_cast<int>(depot);
      long more = 0;
      while (in >> more && more != -1) {
        if (more != depot) fail(source, word, "more than one depot is not supported");
      }
    } else if (word == "EDGE_WEIGHT_SECTION") {
      double w = 0;
      while (in >> w) raw.weights.push_back(w);
      in.clear();  // the next section keyword stopped the numbers
    } else if (word == "TOUR_SECTION" || word == "FIXED_EDGES_SECTION") {
      fail(source, word, "not an instance section");
    } else {
      fail(source, word, "unknown section");
    }
  }
  return raw;
}

std::string header(const Raw& raw, const std::string& key, const std::string& fallback = "") {
  auto it = raw.header.find(key);
  return it == raw.header.end() ? fallback : it->second;
}

DistanceMatrix explicit_matrix(const Raw& raw, std::size_t n, const std::string& source) {
  const std::string format = header(raw, "EDGE_WEIGHT_FORMAT");
  DistanceMatrix m(n);
  std::size_t expected = 0;
  std::vector<std::pair<std::size_t, std::size_t>> order;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const bool take = format == "FULL_MATRIX" || (format == "LOWER_ROW" && j < i) ||
                        (format == "LOWER_DIAG_ROW" && j <= i) || (format == "UPPER_ROW" && j > i) ||
                        (format == "UPPER_DIAG_ROW" && j >= i);
      if (take) order.emplace_back(i, j);
    }
  if (order.empty()) fail(source, "EDGE_WEIGHT_FORMAT", "unsupported value \"" + format + "\"");
  expected = order.size();
  if (raw.weights.size() != expected)
    fail(source, "EDGE_WEIGHT_SECTION", "expected " + std::to_string(expected) + " weights for " + format + ", got " +
                                            std::to_string(raw.weights.size()));
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto [i, j] = order[k];
    m(i, j) = m(j, i) = raw.weights[k];
  }
  return m;
}

// TSPLIB GEO: coordinates are DDD.MM (degrees and minutes); PI and RRR exactly as the TSPLIB document says.
double geo_radians(double v) {
  constexpr double pi = 3.141592;
  const double deg = std::trunc(v);
  return pi * (deg + 5.0 * (v - deg) / 3.0) / 180.0;
}

double geo_distance(Point a, Point b) {
  constexpr double rrr = 6378.388;
  const double lat_a = geo_radians(a.x), lon_a = geo_radians(a.y);
  const double lat_b = geo_radians(b.x), lon_b = geo_radians(b.y);
  const double q1 = std::cos(lon_a - lon_b), q2 = std::cos(lat_a - lat_b), q3 = std::cos(lat_a + lat_b);
  return static_cast<int>(rrr * std::acos(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3)) + 1.0);
}

int vehicles_from_file(const Raw& raw, const std::filesystem::path& path) {
  std::smatch m;
  const std::string stem = path.stem().string();
  if (std::regex_search(stem, m, std::regex("-k([0-9]+)$"))) return std::stoi(m[1]);
  const std::string comment = header(raw, "COMMENT");
  if (std::regex_search(comment, m, std::regex("No of trucks: *([0-9]+)"))) return std::stoi(m[1]);
  return 1;
}

}  // namespace

bool is_benchmark_file(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".vrp" || ext == ".tsp";
}

Instance read_benchmark(const std::filesystem::path& path, const BenchmarkOptions& options) {
  const std::string source = path.string();
  const Raw raw = parse(read_file(path), source);
  const std::size_t n = dimension(raw, source);
  const std::string type = header(raw, "TYPE");
  if (type != "CVRP" && type != "TSP") fail(source, "TYPE", "unsupported value \"" + type + "\" (expected CVRP or TSP)");
  const std::string weight_type = header(raw, "EDGE_WEIGHT_TYPE");

  FixedDistances fixed;
  if (weight_type == "EXPLICIT") {
    fixed.convention = "explicit";
    fixed.matrix = explicit_matrix(raw, n, source);
  } else if (weight_type == "EUC_2D" || weight_type == "GEO") {
    if (raw.coords.size() != n) fail(source, "NODE_COORD_SECTION", "required for " + weight_type);
    fixed.matrix = DistanceMatrix(n);
    fixed.convention = weight_type == "GEO" ? "geo" : (options.euclidean == EuclideanRule::real ? "real" : "rounded");
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        if (i == j) continue;
        const double d = weight_type == "GEO" ? geo_distance(raw.coords[i], raw.coords[j])
                                              : geometry::distance(raw.coords[i], raw.coords[j]);
        fixed.matrix(i, j) = fixed.convention == "rounded" ? static_cast<int>(d + 0.5) : d;
      }
  } else {
    fail(source, "EDGE_WEIGHT_TYPE", "unsupported value \"" + weight_type + "\" (expected EUC_2D, GEO or EXPLICIT)");
  }

  std::vector<Point> positions = !raw.coords.empty() ? raw.coords : raw.display;
  if (positions.empty())
    for (std::size_t i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
      positions.push_back({std::cos(a), std::sin(a)});
    }

  // Reorder so that the depot is location 0, keeping file order for the rest.
  const std::size_t depot = static_cast<std::size_t>(raw.depot - 1);
  std::vector<std::size_t> order{depot};
  for (std::size_t i = 0; i < n; ++i)
    if (i != depot) order.push_back(i);
  DistanceMatrix reordered(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) reordered(i, j) = fixed.matrix(order[i], order[j]);
  fixed.matrix = std::move(reordered);

  Instance::Data d;
  d.name = header(raw, "NAME", path.stem().string());
  if (d.name.ends_with(".tsp") || d.name.ends_with(".vrp")) d.name = d.name.substr(0, d.name.size() - 4);
  geometry::Box box{positions[0], positions[0]};
  for (Point p : positions) {
    box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y)};
    box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y)};
  }
  d.bounds = {box.min - Point{1.0, 1.0}, box.max + Point{1.0, 1.0}};
  d.base = positions[depot];
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t node = order[k];
    const double demand = raw.demands.empty() ? 0.0 : raw.demands[node];
    d.tasks.push_back({std::to_string(node + 1), positions[node], demand, 0.0});
  }
  VehicleType v;
  v.name = "vehicle";
  v.kind = VehicleKind::ground;
  v.count = options.vehicles > 0 ? options.vehicles : vehicles_from_file(raw, path);
  v.speed_mps = 1.0;
  v.range_m = std::numeric_limits<double>::infinity();
  v.payload_kg = std::numeric_limits<double>::infinity();
  if (type == "CVRP") {
    try {
      v.payload_kg = std::stod(header(raw, "CAPACITY"));
    } catch (const std::logic_error&) {
      fail(source, "CAPACITY", "required for CVRP and must be a number");
    }
  }
  d.vehicle_types.push_back(v);
  d.fixed_distances = std::move(fixed);
  try {
    return Instance(std::move(d));
  } catch (const InvalidInstance& e) {
    throw InputError(source + ": " + e.what());
  }
}

std::vector<std::vector<std::string>> read_benchmark_solution(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::string text = read_file(path);
  std::vector<std::vector<std::string>> routes;
  std::istringstream lines(text);
  std::string line;
  if (path.extension() == ".tour") {
    bool in_tour = false;
    std::vector<std::string> tour;
    while (std::getline(lines, line)) {
      const std::string t = trim(line);
      if (t == "TOUR_SECTION") {
        in_tour = true;
      } else if (in_tour) {
        if (t == "-1" || t == "EOF") break;
        std::istringstream nodes(t);
        long node = 0;
        while (nodes >> node) tour.push_back(std::to_string(node));
      }
    }
    if (tour.empty()) fail(source, "TOUR_SECTION", "no tour found");
    // The tour is a cycle; rotate it so that it starts after node 1, the base.
    auto it = std::find(tour.begin(), tour.end(), "1");
    if (it == tour.end()) fail(source, "TOUR_SECTION", "tour does not visit node 1");
    std::rotate(tour.begin(), it, tour.end());
    tour.erase(tour.begin());
    routes.push_back(tour);
    return routes;
  }
  while (std::getline(lines, line)) {
    const std::string t = trim(line);
    if (!t.starts_with("Route")) continue;
    const auto colon = t.find(':');
    if (colon == std::string::npos) fail(source, t, "expected \"Route #k: c1 c2 ...\"");
    std::istringstream customers(t.substr(colon + 1));
    std::vector<std::string> route;
    long c = 0;
    while (customers >> c) route.push_back(std::to_string(c + 1));
    routes.push_back(route);
  }
  if (routes.empty()) fail(source, "Route", "no routes found");
  return routes;
}

}  // namespace rescueplan
