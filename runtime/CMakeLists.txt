# The agent core: freestanding C++ shared by the simulator and the firmware.
add_library(devo_core STATIC core/verifier.cpp core/agent.cpp core/agent_memo.cpp
            core/spring_lanes.cpp core/vm.cpp)
target_include_directories(devo_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(devo_core PRIVATE ${DEVO_WARNINGS} -fno-exceptions -fno-rtti)
add_subdirectory(sim)
