# What the `ovoid` command, the benchmarks and the asset generators share: the pair CSV, the option
# parser (and `ovoid bench`'s options, parsed alike by the command and the study program), output
# files. It depends on core/ only, so that bench/ and assets/ need nothing from app/.
add_library(ovoid_io STATIC
  options.cpp
  output.cpp
  pairs_csv.cpp
  bench_options.cpp
  junit.cpp
)
target_link_libraries(ovoid_io PUBLIC ovoid_core PRIVATE ovoid_warnings)
