#!/usr/bin/env bash
# Builds the libFuzzer targets with Debian's clang and ASan+UBSan (not part
# of the default gcc build):  tests/fuzz/build.sh [OUT_DIR]   (default build-fuzz)
#   fuzz_medit fuzz_gmsh fuzz_vtu fuzz_vtk fuzz_inp fuzz_tetgen  tet-mesh readers + check (fuzz_reader.cpp)
#   fuzz_off fuzz_obj fuzz_stl fuzz_ply fuzz_poly fuzz_smesh  surface reader + validation (fuzz_surface.cpp)
#   fuzz_surface_mesh _msh _vtu _vtk _inp the triangles of a mesh file as a surface (the same)
#   fuzz_inflate                          the zlib decoder of compressed .vtu blocks (fuzz_inflate.cpp)
#   fuzz_optimize                         a valid Medit mesh through optimize_tet_mesh (fuzz_optimize.cpp)
# Run one at a time, niced, one job; see tests/fuzz/README.md, e.g.
#   nice -n 19 OUT_DIR/fuzz_off -max_total_time=660 -timeout=10 -rss_limit_mb=2048 \
#     -max_len=65536 CORPUS_DIR tests/fuzz/seeds/off
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
out="${1:-$root/build-fuzz}"
mkdir -p "$out"
cxx="${CXX_FUZZ:-clang++-14}"
flags=(-std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -I"$root/src" -I"$root/include" -DCGAL_DISABLE_ROUNDING_MATH_CHECK)
sources=("$root"/src/io/tet_mesh_io.cpp "$root"/src/io/read_tet_formats.cpp
         "$root"/src/io/read_surface.cpp "$root"/src/io/validate_surface.cpp
         "$root"/src/io/surface_api.cpp "$root"/src/io/shell_orientation.cpp
         "$root"/src/quality/tet_metrics.cpp "$root"/src/predicates/*.cpp "$root"/src/check/*.cpp
         "$root"/src/io/read_abaqus.cpp "$root"/src/io/write_abaqus.cpp "$root"/src/elements/*.cpp
         "$root"/src/numerics/p2_jacobian.cpp "$root"/src/io/inflate.cpp
         "$root"/src/io/triangulate_polygons.cpp "$root"/src/io/read_whole_file.cpp)
# One object set, shared by every target.
objects=()
for s in "${sources[@]}"; do
  o="$out/$(basename "${s%.cpp}").o"
  "$cxx" "${flags[@]/-fsanitize=fuzzer,/-fsanitize=fuzzer-no-link,}" -c "$s" -o "$o"
  objects+=("$o")
done
for format in medit gmsh vtu vtk inp tetgen; do
  "$cxx" "${flags[@]}" -DTETFRONT_FUZZ_FORMAT="\"$format\"" "$root/tests/fuzz/fuzz_reader.cpp" \
    "${objects[@]}" -lgmp -lmpfr -o "$out/fuzz_$format"
done
for format in off obj stl ply poly smesh; do
  "$cxx" "${flags[@]}" -DTETFRONT_FUZZ_FORMAT="\"$format\"" "$root/tests/fuzz/fuzz_surface.cpp" \
    "${objects[@]}" -lgmp -lmpfr -o "$out/fuzz_$format"
done
# The decoder of compressed .vtu blocks alone.
"$cxx" "${flags[@]}" "$root/tests/fuzz/fuzz_inflate.cpp" "$out/inflate.o" -o "$out/fuzz_inflate"
# The mesh formats read as surfaces (their triangles), the same reader and validation.
for format in mesh msh vtu vtk inp; do
  "$cxx" "${flags[@]}" -DTETFRONT_FUZZ_FORMAT="\"$format\"" "$root/tests/fuzz/fuzz_surface.cpp" \
    "${objects[@]}" -lgmp -lmpfr -o "$out/fuzz_surface_$format"
done
# The optimiser needs the whole library (but the command line).
library=()
for s in $(find "$root/src" -name '*.cpp' -not -path '*/cli/*' | sort); do
  o="$out/lib_$(echo "${s#$root/src/}" | tr / _ | sed 's/\.cpp$//').o"
  "$cxx" "${flags[@]/-fsanitize=fuzzer,/-fsanitize=fuzzer-no-link,}" -c "$s" -o "$o"
  library+=("$o")
done
"$cxx" "${flags[@]}" "$root/tests/fuzz/fuzz_optimize.cpp" "${library[@]}" -lgmp -lmpfr -lpthread \
  -o "$out/fuzz_optimize"
echo "built: $(ls "$out"/fuzz_* | tr '\n' ' ')"
