#!/usr/bin/env bash
# ctest: installs this build into an empty prefix, then runs the example
# plugin tutorial from the installed tree (it builds tutorials/plugins/
# exampleModels/src out of tree with find_package(soilSPH) and runs its case)
# in an environment that holds nothing but the install's etc/bashrc.
#   examplePlugin.sh BUILD_DIR
set -euo pipefail
build=$1
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
env -i HOME="$HOME" PATH=/usr/local/bin:/usr/bin:/bin bash -c \
    ". '$prefix/etc/bashrc' && \"\$SOILSPH_TUTORIALS/plugins/exampleModels/Allrun\""
