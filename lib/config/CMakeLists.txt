# Typed configuration: describe() field lists, the strict YAML reader, the
# YAML writer, schema tables and --set overrides. Generic: no robot or runner
# knowledge, so every component can describe its own parameter structs.
pab_add_component(config
  SOURCES did_you_mean.cpp value_codec.cpp yaml_reader.cpp schema.cpp overrides.cpp
  DEPENDS pab::common yaml-cpp Eigen3::Eigen)
