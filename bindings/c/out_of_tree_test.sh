#!/usr/bin/env bash
# Installs the build into a scratch prefix, builds examples/c_host and
# examples/cpp_host out of tree against it with find_package(Sheen), and
# runs them there, and runs the installed tools: the installed tree is
# complete (headers, library, package config, tools, shaders and their
# headers, the OpenImageIO services beside the library) without the build
# tree, and the library exports the C API only.
#     out_of_tree_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
# libsheen exports the C API only (bindings/c/sheen.map).
others=$(nm -D --defined-only "$scratch/prefix/lib/libsheen.so" | awk '{print $3}' | grep -v '^sheen_' || true)
if [ -n "$others" ]; then echo "libsheen exports more than sheen_*:"; echo "$others" | head; exit 1; fi
# Each example host: configured, built and run against the prefix alone.
for host in c_host cpp_host; do
    cmake -S "$source/examples/$host" -B "$scratch/$host" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" \
        -DCMAKE_BUILD_TYPE=Release > "$scratch/configure.log" || { cat "$scratch/configure.log"; exit 1; }
    cmake --build "$scratch/$host" > "$scratch/build.log" || { cat "$scratch/build.log"; exit 1; }
    # The build tree's libraries must not be what the host finds.
    if ldd "$scratch/$host/$host" | grep -q "$build"; then
        echo "$host links the build tree:"; ldd "$scratch/$host/$host"; exit 1
    fi
done
cd "$scratch"
# The installed tools on their own: slc takes Sheen's shader headers from
# the prefix (the #line markers name the file it read), slrun shades what
# it wrote, sltell reads an installed standard shader.
bin="$scratch/prefix/bin"
for tool in slc sltell slrun slbake slrender; do
    if ldd "$bin/$tool" | grep -q "$build"; then echo "$tool links the build tree:"; ldd "$bin/$tool"; exit 1; fi
done
printf '#include "normals.h"\nsurface ramp(output varying float o = 0) { o = 2 * u + 0 * zcomp(shadingnormal(N)); }\n' > ramp.sl
"$bin/slc" -E ramp.sl > ramp.i
grep -q "^#line [0-9]* \"$scratch/prefix/share/sheen/include/normals.h\"" ramp.i ||
    { echo "the installed slc does not read the installed normals.h:"; grep '^#line' ramp.i; exit 1; }
"$bin/slc" ramp.sl
"$bin/slrun" -g 3 1 --print o ramp.slo > ramp.txt
test "$(tr '\n' ' ' < ramp.txt)" = "0 1 2 " || { echo "the installed slrun shades ramp as:"; cat ramp.txt; exit 1; }
"$bin/sltell" "$scratch/prefix/share/sheen/shaders/plastic.slo" > plastic.txt
grep -q '"specularcolor" "parameter uniform color"' plastic.txt || { cat plastic.txt; exit 1; }
# slrender's shader path ends with the installed standard shaders: a shader
# it cannot find names that folder among those searched, and plastic renders.
printf 'Format 8 8 1\nDisplay "%s" "file" "rgba"\nWorldBegin\nSurface "%s"\nTranslate 0 0 5\nSphere 1 -1 1 360\nWorldEnd\n' \
    plastic.tif plastic > plastic.rib
"$bin/slrender" plastic.rib && test -s plastic.tif
sed 's/"plastic"/"nosuch"/' plastic.rib > nosuch.rib
if "$bin/slrender" nosuch.rib 2> nosuch.txt; then echo "slrender rendered an unknown shader"; exit 1; fi
grep -q "searched .*$scratch/prefix/share/sheen/shaders" nosuch.txt ||
    { echo "the installed slrender does not search the installed shaders:"; cat nosuch.txt; exit 1; }
env -u SHEEN_OIIO_LIBRARY "$scratch/c_host/c_host" "$scratch/prefix/share/sheen/stdlib" out.png
test -s out.png
env -u SHEEN_OIIO_LIBRARY "$scratch/cpp_host/cpp_host" | tee cpp_host.log
grep -q "see its colour: ok" cpp_host.log
echo "installed: $(cd "$scratch/prefix" && find . -type f | sort | tr '\n' ' ')"
