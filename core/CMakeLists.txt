# libcamctl_core: algorithms only (Eigen, Bullet, TBB) — no OSG, no GL.
file(GLOB_RECURSE CAMCTL_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
camctl_add_library(camctl_core EXPORT camctlTargets HEADERS camctl SOURCES ${CAMCTL_CORE_SOURCES})
target_include_directories(camctl_core SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
target_link_libraries(camctl_core PUBLIC Eigen3::Eigen Threads::Threads TBB::tbb ${BULLET_LIBRARIES})
