# Robot-centred rolling window with nav2 cost values, row-major from the origin corner.
uint32 CAPACITY=262144
uint32 MOVER_CAPACITY=16
uint8 FREE=0
uint8 INSCRIBED=253
uint8 LETHAL=254
uint8 UNKNOWN=255
builtin_interfaces/Time stamp
builtin_interfaces/Time source_stamp  # of the PointCloud it was built from
float32 origin_x    # world position of the corner of cell (0, 0) [m]
float32 origin_y
float32 resolution  # [m/cell]
uint32 width        # cells along x
uint32 height       # cells along y; width * height <= CAPACITY
uint8[262144] cells
uint32 mover_count  # <= MOVER_CAPACITY: the movers tracked at the scan
TrackedMover[16] movers
