#include "formulation/exact/milp_cbc.h"

#include <CbcEventHandler.hpp>
#include <CbcModel.hpp>
#include <CbcSolver.hpp>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string>

namespace rescueplan::exact {
namespace {

// CBC's own "-sec" with "-timeMode elapsed" is read at node boundaries of its main tree only; root cuts,
// heuristics and their sub-trees ran on past it (110 s for 60). This handler asks the termination condition
// at every event CBC raises, sub-trees and heuristic passes included, and stops the run when it holds.
class StopAtDeadline : public CbcEventHandler {
 public:
  explicit StopAtDeadline(Termination stop) : stop_(std::move(stop)) {}
  CbcAction event(CbcEvent) override { return stop_({}) ? stop : noAction; }
  CbcEventHandler* clone() const override { return new StopAtDeadline(*this); }

 private:
  Termination stop_;
};

}  // namespace

CbcRun run_cbc(const OsiClpSolverInterface& lp, const CbcLimits& limits, int log_level) {
  CbcRun run;
  OsiClpSolverInterface root(lp);
  root.messageHandler()->setLogLevel(0);
  root.initialSolve();
  if (root.isProvenOptimal()) run.root = root.getObjValue();
  CbcModel model(lp);
  StopAtDeadline handler(limits.stop);
  if (!limits.stop.never()) model.passInEventHandler(&handler);
  CbcSolverUsefulData data;
  CbcMain0(model, data);
  model.setLogLevel(log_level);
  std::vector<std::string> args{"rescueplan", "-log", std::to_string(log_level), "-randomSeed",
                                std::to_string(limits.seed), "-randomCbcSeed", std::to_string(limits.seed)};
  if (const auto left = limits.stop.seconds_left()) {
    // CBC checks its own limit only between its steps and then finishes the step it is in: with the full
    // remaining time paper-30 took 34 s for 30. Asked for 90 % of it, CBC ends its work before the deadline
    // in most runs; the handler above still stops it at the deadline itself.
    for (const char* a : {"-timeMode", "elapsed", "-sec"}) args.emplace_back(a);
    args.push_back(fmt::format("{:.3f}", std::max(0.9 * *left, 0.001)));
  }
  if (std::isfinite(limits.cutoff)) {
    args.emplace_back("-cutoff");
    args.push_back(fmt::format("{:.17g}", limits.cutoff));
  }
  if (limits.max_nodes > 0) {
    args.emplace_back("-maxNodes");
    args.push_back(std::to_string(limits.max_nodes));
  }
  args.emplace_back("-solve");
  args.emplace_back("-quit");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  CbcMain1(static_cast<int>(argv.size()), argv.data(), model, [](CbcModel*, int) { return 0; }, data);
  run.proven_optimal = model.isProvenOptimal();
  run.proven_infeasible = model.isProvenInfeasible();
  run.stopped = !run.proven_optimal && !run.proven_infeasible;
  run.nodes = model.getNodeCount();
  run.bound = model.getBestPossibleObjValue();
  if (const double* x = model.bestSolution(); x != nullptr) {
    run.has_solution = true;
    run.solution.assign(x, x + model.getNumCols());
    run.objective = model.getObjValue();
  }
  if (run.proven_optimal && run.has_solution) run.bound = std::max(run.bound, run.objective - 1e-9 * std::abs(run.objective));
  return run;
}

}  // namespace rescueplan::exact
