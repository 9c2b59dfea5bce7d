# Fig. 2 of the paper (the three 16 × 16 samples) drawn with /usr/bin/python3 + matplotlib:
#   cmake --build <build> --target fig02_samples     (PNG, SVG and sample files in <build>/fig02)
add_custom_target(fig02_samples
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/fig02_samples.py"
          --gouge-sample "$<TARGET_FILE:gouge-sample>" --out "${PROJECT_BINARY_DIR}/fig02"
  DEPENDS gouge-sample
  COMMENT "Drawing Fig. 2 (samples) into ${PROJECT_BINARY_DIR}/fig02"
  VERBATIM)
