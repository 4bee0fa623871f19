"""Job files to typed library objects: one parse path per job (TOML, SI units).

Each module reads one job's TOML tables into the library's frozen value objects and checks them
through the objects' own checks, so that a command, a study and a test parse a job the same way.
"""
