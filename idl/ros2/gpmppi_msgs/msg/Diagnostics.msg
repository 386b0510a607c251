# Health of one component over the last period.
builtin_interfaces/Time stamp
uint8[32] name     # NUL-padded component name
uint32 cycles
uint32 dropped     # inputs overwritten before being processed
uint32 rejected    # inputs refused by validation
float32 cycle_ms_mean
float32 cycle_ms_max
uint8[32] state    # NUL-padded: what the component is doing (cmd_mux: its input, none, e-stop)
