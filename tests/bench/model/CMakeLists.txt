set(support ${PROJECT_SOURCE_DIR}/tests/support)
pab_add_benchmark(model_bench
  SOURCES model_bench.cpp ${support}/mujoco_reference.cpp ${support}/random_urdf.cpp
  DEPENDS pab::model mujoco::mujoco urdfdom::urdfdom_model)
