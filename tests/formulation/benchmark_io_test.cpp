// CVRPLIB and TSPLIB readers: the published optimal solutions evaluate to their known values, explicit matrices
// read entry by entry, GEO distances are symmetric integers, and bad files are refused naming the field.

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "formulation/benchmark_io.h"
#include "formulation/evaluate.h"
#include "formulation/input_error.h"
#include "tests/formulation/test_data.h"

namespace rescueplan {
namespace {

using testing::benchmark_file;

// One route per vehicle, named vehicle-1..k; each path is base, the task positions in order, base.
Plan plan_from_solution(const Instance& instance, const std::vector<std::vector<std::string>>& solution) {
  Plan plan;
  plan.scenario = instance.name();
  for (std::size_t k = 0; k < solution.size(); ++k) {
    Route r;
    r.vehicle = "vehicle-" + std::to_string(k + 1);
    r.tasks = solution[k];
    r.path.push_back(instance.base());
    for (const std::string& id : r.tasks) {
      const auto t = instance.task_index(id);
      if (!t) throw std::logic_error("solution names unknown task " + id);
      r.path.push_back(instance.tasks()[*t].position);
    }
    r.path.push_back(instance.base());
    plan.routes.push_back(std::move(r));
  }
  return plan;
}

struct KnownOptimum {
  const char* instance;  // file stem
  const char* folder;    // cvrp or tsp
  const char* solution;  // file name of the solution beside it
  double value;
};

void PrintTo(const KnownOptimum& k, std::ostream* os) { *os << k.instance; }

class KnownSolution : public ::testing::TestWithParam<KnownOptimum> {};

TEST_P(KnownSolution, EvaluatesToTheKnownOptimum) {
  const KnownOptimum& k = GetParam();
  const std::string folder = k.folder;
  const Instance instance =
      read_benchmark(benchmark_file(folder + "/" + k.instance + (folder == "cvrp" ? ".vrp" : ".tsp")), {});
  const auto solution = read_benchmark_solution(benchmark_file(folder + "/" + k.solution));
  ASSERT_LE(solution.size(), instance.vehicles().size());
  const Plan plan = plan_from_solution(instance, solution);
  const Evaluation e = evaluate(instance, plan);
  EXPECT_EQ(std::round(e.summary.total_distance_m), k.value);
  // The rounded, GEO and explicit conventions give integer lengths: no rounding was needed.
  EXPECT_EQ(e.summary.total_distance_m, k.value);

  // Every customer exactly once.
  std::multiset<std::string> visited;
  for (const auto& route : solution) visited.insert(route.begin(), route.end());
  EXPECT_EQ(visited.size(), instance.num_tasks());
  for (const Task& t : instance.tasks()) EXPECT_EQ(visited.count(t.id), 1u) << t.id;
}

// The CVRP optima are feasible for the file's capacity.
class KnownCvrpSolution : public KnownSolution {};

TEST_P(KnownCvrpSolution, RespectsTheCapacity) {
  const KnownOptimum& k = GetParam();
  const Instance instance = read_benchmark(benchmark_file(std::string("cvrp/") + k.instance + ".vrp"), {});
  const Plan plan = plan_from_solution(instance, read_benchmark_solution(benchmark_file(std::string("cvrp/") + k.solution)));
  const double capacity = instance.vehicle_types()[0].payload_kg;
  ASSERT_TRUE(std::isfinite(capacity));
  const Evaluation e = evaluate(instance, plan);
  for (std::size_t r = 0; r < e.routes.size(); ++r)
    EXPECT_LE(e.routes[r].load_kg, capacity) << plan.routes[r].vehicle;
}

std::string instance_name(const ::testing::TestParamInfo<KnownOptimum>& info) {
  std::string name = info.param.instance;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

const KnownOptimum cvrp_optima[] = {{"A-n32-k5", "cvrp", "A-n32-k5.sol", 784},
                                    {"P-n16-k8", "cvrp", "P-n16-k8.sol", 450},
                                    {"E-n13-k4", "cvrp", "E-n13-k4.sol", 247}};
const KnownOptimum tsp_optima[] = {{"eil51", "tsp", "eil51.opt.tour", 426},
                                   {"berlin52", "tsp", "berlin52.opt.tour", 7542},
                                   {"eil76", "tsp", "eil76.opt.tour", 538},
                                   {"ulysses16", "tsp", "ulysses16.opt.tour", 6859},
                                   {"ulysses22", "tsp", "ulysses22.opt.tour", 7013}};

INSTANTIATE_TEST_SUITE_P(Cvrp, KnownSolution, ::testing::ValuesIn(cvrp_optima), instance_name);
INSTANTIATE_TEST_SUITE_P(Tsp, KnownSolution, ::testing::ValuesIn(tsp_optima), instance_name);
INSTANTIATE_TEST_SUITE_P(Cvrp, KnownCvrpSolution, ::testing::ValuesIn(cvrp_optima), instance_name);

TEST(BenchmarkReader, CvrpFileGivesDepotBaseCapacityAndVehicleCount) {
  const Instance a = read_benchmark(benchmark_file("cvrp/A-n32-k5.vrp"), {});
  EXPECT_EQ(a.name(), "A-n32-k5");
  EXPECT_EQ(a.num_tasks(), 31u);
  EXPECT_EQ(a.base(), (Point{82, 76}));
  EXPECT_EQ(a.tasks()[0].id, "2");
  EXPECT_EQ(a.tasks()[0].position, (Point{96, 44}));
  EXPECT_EQ(a.vehicles().size(), 5u);
  EXPECT_EQ(a.vehicles()[0].name, "vehicle-1");
  EXPECT_DOUBLE_EQ(a.vehicle_types()[0].payload_kg, 100.0);
  EXPECT_TRUE(std::isinf(a.vehicle_types()[0].range_m));
  // d(1, 2) = nint(sqrt(14^2 + 32^2)) = nint(34.93) = 35.
  EXPECT_EQ(a.fixed_distances()->matrix(0, 1), 35.0);
}

TEST(BenchmarkReader, VehicleOptionOverridesTheFileCount) {
  BenchmarkOptions options;
  options.vehicles = 7;
  EXPECT_EQ(read_benchmark(benchmark_file("cvrp/A-n32-k5.vrp"), options).vehicles().size(), 7u);
}

TEST(BenchmarkReader, RealEuclideanRuleKeepsFractions) {
  BenchmarkOptions options;
  options.euclidean = EuclideanRule::real;
  const Instance a = read_benchmark(benchmark_file("cvrp/A-n32-k5.vrp"), options);
  EXPECT_EQ(a.fixed_distances()->convention, "real");
  EXPECT_DOUBLE_EQ(a.fixed_distances()->matrix(0, 1), std::hypot(14.0, 32.0));
}

TEST(BenchmarkReader, TspFileHasUnlimitedPayloadAndOneVehicle) {
  const Instance t = read_benchmark(benchmark_file("tsp/ulysses16.tsp"), {});
  EXPECT_EQ(t.name(), "ulysses16");  // "ulysses16.tsp" in the file, without the extension
  EXPECT_EQ(t.vehicles().size(), 1u);
  EXPECT_TRUE(std::isinf(t.vehicle_types()[0].payload_kg));
  EXPECT_EQ(t.fixed_distances()->convention, "geo");
}

// gr17's LOWER_DIAG_ROW section, row by row: row i holds d(i, 1..i) (1-based nodes).
TEST(BenchmarkReader, Gr17LowerDiagRowMatchesTheFile) {
  const Instance g = read_benchmark(benchmark_file("tsp/gr17.tsp"), {});
  ASSERT_EQ(g.num_tasks(), 16u);
  const DistanceMatrix& m = g.fixed_distances()->matrix;
  EXPECT_EQ(g.fixed_distances()->convention, "explicit");
  auto d = [&](std::size_t i, std::size_t j) { return m(i - 1, j - 1); };  // node 1 is the base, index 0
  EXPECT_EQ(d(1, 2), 633);
  EXPECT_EQ(d(1, 3), 257);
  EXPECT_EQ(d(2, 3), 390);
  EXPECT_EQ(d(1, 4), 91);
  EXPECT_EQ(d(2, 4), 661);
  EXPECT_EQ(d(3, 4), 228);
  EXPECT_EQ(d(17, 1), 121);
  EXPECT_EQ(d(17, 16), 336);
  EXPECT_EQ(d(16, 15), 483);
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_EQ(m(i, i), 0.0);
    for (std::size_t j = 0; j < m.size(); ++j) EXPECT_EQ(m(i, j), m(j, i));
  }
}

TEST(BenchmarkReader, Burma14GeoDistancesAreSymmetricIntegers) {
  const Instance b = read_benchmark(benchmark_file("tsp/burma14.tsp"), {});
  ASSERT_EQ(b.num_tasks(), 13u);
  const DistanceMatrix& m = b.fixed_distances()->matrix;
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_EQ(m(i, i), 0.0);
    for (std::size_t j = 0; j < m.size(); ++j) {
      EXPECT_EQ(m(i, j), m(j, i)) << i << ", " << j;
      EXPECT_EQ(m(i, j), std::trunc(m(i, j))) << i << ", " << j;
      if (i != j) {
        EXPECT_GT(m(i, j), 0.0) << i << ", " << j;
      }
    }
  }
  // TSPLIB's GEO formula by hand for nodes 1 (16.47, 96.10) and 2 (16.47, 94.44): 153 km.
  EXPECT_EQ(m(0, 1), 153.0);
}

TEST(BenchmarkReader, ExplicitLowerRowFillsBothTriangles) {
  // E-n13-k4's LOWER_ROW section starts with d(2,1) = 9, d(3,1) = 14, d(3,2) = 21.
  const Instance e = read_benchmark(benchmark_file("cvrp/E-n13-k4.vrp"), {});
  const DistanceMatrix& m = e.fixed_distances()->matrix;
  EXPECT_EQ(m(1, 0), 9.0);
  EXPECT_EQ(m(0, 1), 9.0);
  EXPECT_EQ(m(2, 0), 14.0);
  EXPECT_EQ(m(2, 1), 21.0);
  EXPECT_EQ(m(1, 2), 21.0);
  EXPECT_EQ(m(12, 11), 10.0);  // the section's last entry, d(13, 12)
  EXPECT_EQ(e.vehicles().size(), 4u);
  EXPECT_DOUBLE_EQ(e.vehicle_types()[0].payload_kg, 6000.0);
  EXPECT_DOUBLE_EQ(e.tasks()[0].demand_kg, 1200.0);
}

// Every instance listed in known-values.csv with a fixed fleet loads, with the vehicle count of its row (the
// X set, listed with an unlimited fleet, is not copied into tests/data).
TEST(BenchmarkReader, EveryListedInstanceLoads) {
  std::ifstream csv(benchmark_file("known-values.csv"));
  ASSERT_TRUE(csv) << "cannot read known-values.csv";
  std::string line;
  std::getline(csv, line);  // header
  int loaded = 0;
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    std::string instance, problem, vehicles;
    std::getline(row, instance, ',');
    std::getline(row, problem, ',');
    std::getline(row, vehicles, ',');
    if ((problem != "cvrp" && problem != "tsp") || vehicles == "unlimited") continue;
    SCOPED_TRACE(instance);
    const auto path = benchmark_file(problem + "/" + instance + (problem == "cvrp" ? ".vrp" : ".tsp"));
    const Instance i = read_benchmark(path, {});
    EXPECT_EQ(i.vehicles().size(), static_cast<std::size_t>(std::stoi(vehicles)));
    ++loaded;
  }
  EXPECT_EQ(loaded, 19);
}

void expect_benchmark_refused(const std::string& fixture, const std::string& field, const std::string& problem) {
  const auto path = testing::test_data("benchmarks/" + fixture);
  try {
    read_benchmark(path, {});
    ADD_FAILURE() << path << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    const std::string prefix = path.string() + ": " + field + ": ";
    EXPECT_TRUE(message.starts_with(prefix)) << "message: " << message << "\nexpected prefix: " << prefix;
    EXPECT_NE(message.find(problem), std::string::npos) << "message: " << message << "\nexpected: " << problem;
  }
}

TEST(BenchmarkRefusal, UnknownEdgeWeightTypeNamesTheValue) {
  expect_benchmark_refused("UnknownEdgeWeightType.tsp", "EDGE_WEIGHT_TYPE", "unsupported value \"ATT\"");
}
TEST(BenchmarkRefusal, MissingDimensionNamesTheField) {
  expect_benchmark_refused("MissingDimension.vrp", "DIMENSION", "required field is missing");
}
TEST(BenchmarkRefusal, TruncatedNodeCoordSectionSaysHowManyEntries) {
  expect_benchmark_refused("TruncatedNodeCoordSection.tsp", "NODE_COORD_SECTION", "expected 5 entries, got 3");
}

}  // namespace
}  // namespace rescueplan
