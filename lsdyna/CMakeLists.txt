# The skin law as LS-DYNA user material 41 (umat_skin.f): compiled here by gfortran for the
# harness test (tests/umat_test.cpp) that checks it against the C++ law; README.md says how
# to build it into LS-DYNA.
enable_language(Fortran)
add_library(dermadyn_umat_skin STATIC umat_skin.f)
# Fixed form, as LS-DYNA's dyn21umats.f; the C++ flags' -Wpedantic is C++-only in spirit.
target_compile_options(dermadyn_umat_skin PRIVATE
  $<$<COMPILE_LANGUAGE:Fortran>:-ffixed-form -fimplicit-none -Wno-pedantic>)
