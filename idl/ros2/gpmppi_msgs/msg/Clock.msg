# Simulation time. In lockstep, tick k is published once per control step.
builtin_interfaces/Time stamp
uint32 tick
uint32 scan_tick  # 1 when a PointCloud is published at this tick
