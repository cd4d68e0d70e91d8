#include "formulation/benchmark_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>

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

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return "";
  return std::string(s.substr(b, s.find_last_not_of(" \t\r") - b + 1));
}

[[noreturn]] void fail(const std::string& source, const std::string& field, const std::string& problem) {
  throw InputError(source + ": " + field + ": " + problem);
}

// The whole of `s` as a finite number (from_chars: no locale, no partial "5abc", no silent overflow).
std::optional<double> to_number(std::string_view s) {
  if (s.starts_with('+')) s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The whole of `s` as an integer within [lo, hi].
std::optional<long long> to_integer(std::string_view s, long long lo, long long hi) {
  if (s.starts_with('+')) s.remove_prefix(1);
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi) return std::nullopt;
  return v;
}

// Whitespace-separated words of the sections, read in place.
class Tokens {
 public:
  explicit Tokens(std::string_view text) : text_(text) {}
  std::optional<std::string_view> peek() {
    pos_ = std::min(text_.find_first_not_of(" \t\r\n", pos_), text_.size());
    if (pos_ == text_.size()) return std::nullopt;
    const std::size_t end = std::min(text_.find_first_of(" \t\r\n", pos_), text_.size());
    return text_.substr(pos_, end - pos_);
  }
  std::optional<std::string_view> next() {
    const auto word = peek();
    if (word) pos_ += word->size();
    return word;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

std::size_t dimension(const Raw& raw, const std::string& source) {
  auto it = raw.header.find("DIMENSION");
  if (it == raw.header.end()) fail(source, "DIMENSION", "required field is missing");
  const auto d = to_integer(it->second, 1, static_cast<long long>(max_tasks) + 1);
  if (!d)
    fail(source, "DIMENSION",
         fmt::format("must be an integer between 1 and {}, got {}", max_tasks + 1, quote_input(it->second)));
  return static_cast<std::size_t>(*d);
}

// A node section: `n` lines "id value...", ids 1..n in order, each value a finite number within the
// coordinate limit.
void read_node_section(Tokens& in, std::size_t n, int values, const std::string& section, const std::string& source,
                       std::vector<double>& out) {
  for (std::size_t i = 0; i < n; ++i) {
    // A section that stops early runs into the next keyword (or the end) where a node number should be.
    if (const auto ahead = in.peek(); !ahead || !to_number(*ahead))
      fail(source, section, fmt::format("expected {} entries, got {}", n, i));
    const auto word = in.next();
    const auto id = to_integer(*word, 1, static_cast<long long>(n));
    if (!id || *id != static_cast<long long>(i + 1))
      fail(source, section, fmt::format("expected node {}, got {}", i + 1, quote_input(*word)));
    for (int v = 0; v < values; ++v) {
      const auto value_word = in.next();
      const auto x = value_word ? to_number(*value_word) : std::nullopt;
      if (!x)
        fail(source, section, fmt::format("node {}: expected a finite number, got {}", i + 1,
                                          value_word ? quote_input(*value_word) : std::string("the end of the file")));
      if (std::abs(*x) > max_length_m)
        fail(source, section, fmt::format("node {}: {:g} is beyond the limit of {:g}", i + 1, *x, max_length_m));
      out.push_back(*x);
    }
  }
}

std::string header(const Raw& raw, const std::string& key, const std::string& fallback = "") {
  auto it = raw.header.find(key);
  return it == raw.header.end() ? fallback : it->second;
}

// Which (i, j) of the matrix an EDGE_WEIGHT_FORMAT lists, row by row; nullopt for a format not supported.
std::optional<bool (*)(std::size_t, std::size_t)> weight_layout(const std::string& format) {
  if (format == "FULL_MATRIX") return [](std::size_t, std::size_t) { return true; };
  if (format == "LOWER_ROW") return [](std::size_t i, std::size_t j) { return j < i; };
  if (format == "LOWER_DIAG_ROW") return [](std::size_t i, std::size_t j) { return j <= i; };
  if (format == "UPPER_ROW") return [](std::size_t i, std::size_t j) { return j > i; };
  if (format == "UPPER_DIAG_ROW") return [](std::size_t i, std::size_t j) { return j >= i; };
  return std::nullopt;
}

// How many weights the format lists for n nodes, known before any is read.
std::size_t weight_count(const std::string& format, std::size_t n) {
  if (format == "FULL_MATRIX") return n * n;
  if (format == "LOWER_ROW" || format == "UPPER_ROW") return n * (n - 1) / 2;
  return n * (n + 1) / 2;
}

void read_weight_section(Tokens& in, const Raw& raw, std::size_t n, const std::string& source, std::vector<double>& out) {
  const std::string format = header(raw, "EDGE_WEIGHT_FORMAT");
  if (!weight_layout(format)) fail(source, "EDGE_WEIGHT_FORMAT", "unsupported value " + quote_input(format));
  // The count is checked against the numbers actually there before anything of size n^2 is allocated.
  const std::size_t expected = weight_count(format, n);
  const std::string what = fmt::format("weights ({}, DIMENSION {})", format, n);
  while (const auto word = in.peek()) {
    const auto w = to_number(*word);
    if (!w) {
      // A word that looks numeric but is not a finite number is a bad weight, not the next section.
      const char c = word->front();
      if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.')
        fail(source, "EDGE_WEIGHT_SECTION", fmt::format("weight {}: expected a finite number, got {}", out.size() + 1,
                                                         quote_input(*word)));
      break;
    }
    if (out.size() == expected) fail(source, "EDGE_WEIGHT_SECTION", fmt::format("more than the {} expected {}", expected, what));
    out.push_back(*w);
    in.next();
  }
  if (out.size() != expected)
    fail(source, "EDGE_WEIGHT_SECTION", fmt::format("expected {} {}, got {}", expected, what, out.size()));
}

Raw parse(const std::string& text, const std::string& source) {
  Raw raw;
  std::size_t pos = 0;  // the start of the first section keyword, once found
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    const std::string t = trim(std::string_view(text).substr(pos, eol - pos));
    if (!t.empty()) {
      if (t.find("_SECTION") != std::string::npos || t == "EOF") break;
      const auto colon = t.find(':');
      if (colon == std::string::npos) fail(source, "header", "expected \"KEY : VALUE\", got " + quote_input(t));
      const std::string key = trim(std::string_view(t).substr(0, colon));
      if (!raw.header.emplace(key, trim(std::string_view(t).substr(colon + 1))).second)
        fail(source, shortened(key, 60), "given twice");
    }
    pos = eol + 1;
  }
  const std::size_t n = dimension(raw, source);
  Tokens in(std::string_view(text).substr(std::min(pos, text.size())));
  std::string last_section = "header";
  while (const auto next = in.next()) {
    const std::string word(*next);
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
      const auto first = in.next();
      const auto depot = first ? to_integer(*first, 1, static_cast<long long>(n)) : std::nullopt;
      if (!depot) fail(source, word, fmt::format("expected a depot node between 1 and {}", n));
      raw.depot = static_cast<int>(*depot);
      while (const auto more = in.next()) {
        if (*more == "-1") break;
        const auto other = to_integer(*more, 1, static_cast<long long>(n));
        if (!other) fail(source, word, "expected a node number or -1, got " + quote_input(*more));
        if (*other != *depot) fail(source, word, "more than one depot is not supported");
      }
    } else if (word == "EDGE_WEIGHT_SECTION") {
      read_weight_section(in, raw, n, source, raw.weights);
    } else if (word == "TOUR_SECTION" || word == "FIXED_EDGES_SECTION") {
      fail(source, word, "not an instance section");
    } else if (to_number(word)) {
      // A number where a section keyword should be: the section before had more entries than DIMENSION.
      fail(source, last_section, fmt::format("more entries than DIMENSION ({}): unexpected {}", n, quote_input(word)));
    } else {
      fail(source, shortened(word, 60), "unknown section");
    }
    last_section = word;
  }
  return raw;
}

// Fills the matrix from the flat weights in the format's order; refuses negative weights, weights beyond the
// length limit and, for a FULL_MATRIX, an asymmetric pair (both kinds of vehicle drive every edge both ways).
DistanceMatrix explicit_matrix(const Raw& raw, std::size_t n, const std::string& source) {
  const std::string format = header(raw, "EDGE_WEIGHT_FORMAT");
  const auto take = weight_layout(format);
  if (!take) fail(source, "EDGE_WEIGHT_FORMAT", "unsupported value " + quote_input(format));
  if (raw.weights.size() != weight_count(format, n))
    fail(source, "EDGE_WEIGHT_SECTION", fmt::format("expected {} weights ({}, DIMENSION {}), got {}",
                                                     weight_count(format, n), format, n, raw.weights.size()));
  DistanceMatrix m(n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (!(*take)(i, j)) continue;
      const double w = raw.weights[k++];
      const std::string entry = fmt::format("entry ({}, {})", i + 1, j + 1);
      if (w < 0.0) fail(source, "EDGE_WEIGHT_SECTION", fmt::format("{} is {:g}: weights must be >= 0", entry, w));
      if (w > max_length_m)
        fail(source, "EDGE_WEIGHT_SECTION", fmt::format("{} is {:g}, beyond the limit of {:g}", entry, w, max_length_m));
      if (format == "FULL_MATRIX" && j < i && w != m(j, i))
        fail(source, "EDGE_WEIGHT_SECTION", fmt::format("{} is {:g} but entry ({}, {}) is {:g}: the matrix must be symmetric",
                                                         entry, w, j + 1, i + 1, m(j, i)));
      m(i, j) = m(j, i) = w;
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
  // Rounding can take the cosine a hair outside [-1, 1], where acos is not a number.
  const double c = std::clamp(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3), -1.0, 1.0);
  return static_cast<int>(rrr * std::acos(c) + 1.0);
}

// The vehicle count a file carries: "-k5" at the end of its name, else "No of trucks: 5" in its COMMENT,
// else 1. A count beyond the fleet limit is refused, naming where it was read.
int vehicles_from_file(const Raw& raw, const std::filesystem::path& path, const std::string& source) {
  auto count = [&](std::string_view digits, const std::string& field) {
    const auto k = to_integer(digits, 1, max_fleet_size);
    if (!k)
      fail(source, field, fmt::format("vehicle count {} must be between 1 and {}", quote_input(digits), max_fleet_size));
    return static_cast<int>(*k);
  };
  const auto is_digit = [](char c) { return c >= '0' && c <= '9'; };
  const std::string stem = path.stem().string();
  const auto k = stem.rfind("-k");
  if (k != std::string::npos && k + 2 < stem.size() && std::all_of(stem.begin() + static_cast<long>(k) + 2, stem.end(), is_digit))
    return count(std::string_view(stem).substr(k + 2), "file name (-k)");
  const std::string comment = header(raw, "COMMENT");
  constexpr std::string_view trucks = "No of trucks:";
  if (const auto at = comment.find(trucks); at != std::string::npos) {
    std::string_view rest = std::string_view(comment).substr(at + trucks.size());
    rest.remove_prefix(std::min(rest.find_first_not_of(' '), rest.size()));
    const std::size_t digits = std::min(rest.find_first_not_of("0123456789"), rest.size());
    if (digits > 0) return count(rest.substr(0, digits), "COMMENT (No of trucks)");
  }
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
  if (type != "CVRP" && type != "TSP") fail(source, "TYPE", "unsupported value " + quote_input(type) + " (expected CVRP or TSP)");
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
    fail(source, "EDGE_WEIGHT_TYPE", "unsupported value " + quote_input(weight_type) + " (expected EUC_2D, GEO or EXPLICIT)");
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
  fixed.matrix = permuted(fixed.matrix, order);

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
  if (options.vehicles > max_fleet_size)
    fail(source, "vehicles", fmt::format("{} is more than the limit of {}", options.vehicles, max_fleet_size));
  v.count = options.vehicles > 0 ? options.vehicles : vehicles_from_file(raw, path, source);
  v.speed_mps = 1.0;
  v.range_m = std::numeric_limits<double>::infinity();
  v.payload_kg = std::numeric_limits<double>::infinity();
  if (type == "CVRP") {
    const auto capacity = to_number(header(raw, "CAPACITY"));
    if (!capacity || *capacity < 0.0 || *capacity > max_mass_kg)
      fail(source, "CAPACITY", fmt::format("required for CVRP: a number between 0 and {:g}, got {}", max_mass_kg,
                                           quote_input(header(raw, "CAPACITY"))));
    v.payload_kg = *capacity;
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
