#pragma once
// The triage colours every picture uses for a task: critical (priority >= 9) red, serious (>= 3) orange,
// other (minor) yellow-green.

namespace rescueplan::app {

struct TriageColour {
  double r, g, b;
};

inline TriageColour triage_colour(double priority) {
  if (priority >= 9.0) return {0.80, 0.00, 0.00};
  if (priority >= 3.0) return {1.00, 0.55, 0.00};
  return {0.45, 0.70, 0.10};
}

}  // namespace rescueplan::app
