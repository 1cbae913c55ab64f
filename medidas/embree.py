#!/usr/bin/env python3
"""Embree 4 (el paquete `embreex` de PyPI) con los mismos rayos primarios
que `medidas/src/bin/malla.rs`: el par de la BVH del cuaderno en
`cargo xtask rendimiento`. No es una prueba: sólo una medición.

Uso: python3 medidas/embree.py MALLA.obj RAYOS

RAYOS es lo que escribe `malla ESCENA RAYOS`: el origen y cada dirección,
tres `f32` little-endian cada uno. Imprime líneas `clave=valor`, como los
programas de `medidas`. Todo corre en un núcleo (la afinidad del proceso se
fija al primero): también la construcción, que Embree haría con todos los
hilos. Si falta `embreex`, lo dice y sale con el código 3.
"""

import os
import sys
import time

try:
    import numpy as np
    from embreex import rtcore_scene
    from embreex.mesh_construction import TriangleMesh
except ImportError as why:
    print(f"embree.py: falta embreex o numpy ({why}): pip install embreex", file=sys.stderr)
    sys.exit(3)


def read_obj(path):
    """Los vértices y las caras (índices desde 0) de un OBJ de `v` y `f`."""
    vertices, faces = [], []
    with open(path, "rb") as f:
        for line in f:
            if line.startswith(b"v "):
                vertices.append(line.split()[1:4])
            elif line.startswith(b"f "):
                idx = [int(w.split(b"/")[0]) for w in line.split()[1:]]
                for k in range(1, len(idx) - 1):  # un polígono en abanico
                    faces.append((idx[0], idx[k], idx[k + 1]))
    v = np.array(vertices, dtype=np.float32)
    f = np.array(faces, dtype=np.int64)
    f = np.where(f < 0, f + len(v), f - 1).astype(np.int32)
    return v, f


def main():
    if len(sys.argv) != 3:
        print("uso: embree.py MALLA.obj RAYOS", file=sys.stderr)
        return 2
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    vertices, faces = read_obj(sys.argv[1])
    data = np.fromfile(sys.argv[2], dtype="<f4").reshape(-1, 3)
    origin, directions = data[0], np.ascontiguousarray(data[1:])
    origins = np.ascontiguousarray(np.broadcast_to(origin, directions.shape))

    # La construcción: crear la escena, la malla y el primer rayo (que la
    # confirma: `rtcCommitScene`).
    start = time.perf_counter()
    scene = rtcore_scene.EmbreeScene()
    TriangleMesh(scene, vertices, faces)
    scene.run(origins[:1], directions[:1])
    build_s = time.perf_counter() - start

    best = None
    for _ in range(3):
        start, start_cpu = time.perf_counter(), time.thread_time()
        ids = scene.run(origins, directions)
        wall, cpu = time.perf_counter() - start, time.thread_time() - start_cpu
        if best is None or wall < best[0]:
            best = (wall, cpu)
    rays = len(directions)
    print(f"embree_triangulos={len(faces)}")
    print(f"embree_construccion_s={build_s:.3f}")
    print(f"embree_rayos={rays}")
    print(f"embree_choques={int((ids >= 0).sum())}")
    print(f"embree_mrayos_s={rays / best[0] / 1e6:.3f}")
    print(f"embree_mrayos_cpu_s={rays / best[1] / 1e6:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
