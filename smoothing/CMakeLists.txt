# rescueplan::smoothing: lands with its own issue.
