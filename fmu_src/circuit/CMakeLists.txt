# The circuit components: physics in small libraries (one folder each), one gp_add_fmu per FMU.
add_subdirectory(prime_mover)
add_subdirectory(line)
