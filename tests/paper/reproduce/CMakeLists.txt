# The paper reproduction as CI runs it (ctest -L paper): the built pab, all
# claims, and the committed reference results/paper/summary.json.
# COST: the longest case (about 110 s), started first (see pab_add_test).
pab_add_test(paper_reproduce SOURCES reproduce_test.cpp LABELS paper TIMEOUT 900 COST 1000)
find_package(nlohmann_json REQUIRED)
target_link_libraries(paper_reproduce PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(paper_reproduce PRIVATE PAB_BINARY="$<TARGET_FILE:pab>")
add_dependencies(paper_reproduce pab)
