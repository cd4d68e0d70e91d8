# rescueplan::validation: lands with its own issue.
