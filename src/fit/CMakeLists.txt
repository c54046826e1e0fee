# target_sources for the fit stage
