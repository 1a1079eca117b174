# Third-party libraries of the follower's armhf build as imported targets with the
# names the host build uses: Eigen (headers), yaml-cpp, PNG::PNG (static, from
# scripts/armhf-sysroot). Their headers are the host's identical -dev packages in
# /usr/include, which Debian's cross compiler searches after its own.
set(lib ${TANDEM_ARMHF_SYSROOT}/usr/lib/arm-linux-gnueabihf)
foreach(f libyaml-cpp.a libpng16.a libz.a)
  if(NOT EXISTS ${lib}/${f})
    message(FATAL_ERROR "${lib}/${f} missing: run scripts/armhf-sysroot (make test does)")
  endif()
endforeach()
add_library(Eigen3::Eigen INTERFACE IMPORTED)
set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES /usr/include/eigen3
                      INTERFACE_SYSTEM_INCLUDE_DIRECTORIES /usr/include/eigen3)
add_library(yaml-cpp STATIC IMPORTED)
set_target_properties(yaml-cpp PROPERTIES IMPORTED_LOCATION ${lib}/libyaml-cpp.a)
add_library(ZLIB::ZLIB STATIC IMPORTED)
set_target_properties(ZLIB::ZLIB PROPERTIES IMPORTED_LOCATION ${lib}/libz.a)
add_library(PNG::PNG STATIC IMPORTED)
set_target_properties(PNG::PNG PROPERTIES IMPORTED_LOCATION ${lib}/libpng16.a
                      INTERFACE_LINK_LIBRARIES "ZLIB::ZLIB;m")
add_custom_target(bench)  # tandem_add_bench() targets exist but are host-only in use

# The IIDC follower's shared libraries (docs/follower.md, IIDC on the board): libdc1394
# and, for the link to resolve its own dependencies, libraw1394/libusb-1.0/libudev. Only
# the dynamically linked IIDC bundle (follower/runtime/bundle) uses them.
foreach(f libdc1394.so.25 libraw1394.so.11 libusb-1.0.so.0 libudev.so.1)
  if(NOT EXISTS ${lib}/${f})
    message(FATAL_ERROR "${lib}/${f} missing: run scripts/armhf-sysroot (make test does)")
  endif()
endforeach()
add_library(Dc1394::Dc1394 SHARED IMPORTED)
set_target_properties(Dc1394::Dc1394 PROPERTIES IMPORTED_LOCATION ${lib}/libdc1394.so.25
                      IMPORTED_SONAME libdc1394.so.25 INTERFACE_LINK_OPTIONS "-Wl,-rpath-link,${lib}")
# Where the bundle's libraries are copied from: Debian's armhf glibc first, then the rest.
set(TANDEM_ARMHF_BUNDLE_LIB_DIRS ${TANDEM_ARMHF_SYSROOT}/lib/arm-linux-gnueabihf ${lib})
