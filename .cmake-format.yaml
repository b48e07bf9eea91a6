# Formatting of the CMake files (scripts/check_format.sh checks it): cmake-format, at the C++ code's 120 columns,
# arguments wrapped along the line as the C++ code's are, not one per line.
format:
  line_width: 120
  tab_size: 4
  max_pargs_hwrap: 64
  max_subgroups_hwrap: 8
  max_rows_cmdline: 12
  dangle_parens: false
markup:
  enable_markup: false
