# rescueplan::heuristics: lands with its own issue.
