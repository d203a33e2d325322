add_executable(cstab-synth cstab_synth.cpp)
target_link_libraries(cstab-synth PRIVATE cstab::core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(cstab-synth PRIVATE -Wall -Wextra)
