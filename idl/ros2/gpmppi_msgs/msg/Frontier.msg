# A high-variance region of the SGP surface: centroid (sensor frame) [rad], mean variance, size [cells].
float32 azimuth
float32 elevation
float32 variance
uint32 cells
