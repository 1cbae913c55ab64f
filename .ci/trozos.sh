#!/usr/bin/env bash
# The course book's GNU parallel command line (tema 4.3, «Más allá de una
# máquina: trozos»), run for real: four tiles of a thesis scene rendered in
# separate processes, joined with --unir, and compared byte for byte with a
# single render. Needs target/release/raytracer (cargo build --release -p
# raytracer) and installs GNU parallel when it is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v parallel >/dev/null 2>&1; then
    echo "installing GNU parallel"
    apt-get update -qq >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq parallel >/dev/null
fi
work=target/ci-trozos
rm -rf "$work"
mkdir -p "$work"
cp escenas/proyecto2-figura-3.5.6.txt "$work/escena.txt"
cd "$work"
raytracer=../release/raytracer
# The book's line, with the program's path from here.
parallel --will-cite "$raytracer" escena.txt --tile {}/4 --threads 1 -o trozo-{}.png ::: 1 2 3 4
# The Slurm array is the same command with the array index as the tile number.
for SLURM_ARRAY_TASK_ID in 4 2 3 1; do
    test -s "trozo-$SLURM_ARRAY_TASK_ID.png"
done
"$raytracer" --unir escena.png trozo-*.png
"$raytracer" escena.txt -o entera.png
cmp escena.png entera.png
echo "tiles from 4 processes joined: byte-identical to the single render"
