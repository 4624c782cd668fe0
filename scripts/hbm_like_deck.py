#!/usr/bin/python3
"""Writes a keyword deck that looks like a region cut out of a human body model, for
`dermadyn run DECK --units mm-ms-kg-kN-GPa` (issue 24 part 3): a block of skin, adipose and
muscle (three parts) on bone, hit by a rigid sphere, in GHBMC's unit system mm, ms, kg, kN, GPa,
long format (*KEYWORD LONG=Y), split over *INCLUDEd files, with numbering gaps, *PARAMETERs,
the two-line *ELEMENT_SOLID form for one part, free-format cards and output keywords dermadyn
skips.

  /usr/bin/python3 scripts/hbm_like_deck.py OUT_DIR --dermadyn build/release/apps/dermadyn
  dermadyn run OUT_DIR/region.k --units mm-ms-kg-kN-GPa --out region-run

--cells NX NY NZ scales the mesh (the 1 M-element import benchmark: 100 100 100).
The skin is the built-in skin-average user-material card (`dermadyn material export-lsdyna`),
converted; adipose and muscle are dermadyn's built-in sets as *MAT_OGDEN_RUBBER cards
(long-time moduli, G_i = g_i G0, PR giving dermadyn's bulk modulus), converted.
"""
import argparse
import math
import os
import subprocess

GPA = 1e-3  # MPa -> GPa
KG = 1e-3  # g -> kg

# Layers from the skin down: name, thickness mm, share of the element layers.
LAYERS = [("skin", 2.0, 2), ("adipose", 6.0, 3), ("muscle", 12.0, 4)]
SIZE_MM = 40.0  # the region's side
RADIUS_MM = 18.5  # a 37 mm sphere
GAP_MM = 0.2


def f20(v):
    """A 20-character real field."""
    text = repr(float(v))
    if len(text) > 20:
        text = "%.13e" % v
    return "%20s" % text


def i20(v):
    return "%20d" % v


def skin_constants(dermadyn):
    """The 36 constants of skin-average's user-material card and its density, in MPa and g."""
    card = subprocess.run([dermadyn, "material", "export-lsdyna", "skin-average"],
                          check=True, capture_output=True, text=True).stdout
    lines = [l for l in card.splitlines() if l and l[0] not in "$*"]
    density = float(lines[0][10:20])
    constants = []
    for line in lines[2:]:
        constants += [float(line[i:i + 10]) for i in range(0, len(line), 10)]
    return density, constants[:36]


def write_materials(path, dermadyn):
    density, cm = skin_constants(dermadyn)
    for i in [0, 1, 4, 6, 8, 10]:  # K, G, mu_1..mu_4: stresses
        cm[i] *= GPA
    out = ["*KEYWORD", "$ materials in mm, ms, kg, kN, GPa",
           "*MAT_USER_DEFINED_MATERIAL_MODELS_TITLE", "skin (dermadyn skin-average, converted)",
           i20(1) + f20(density * KG) + i20(41) + i20(36) + i20(38) + i20(0) + i20(1) + i20(2),
           i20(0) + i20(1) + i20(0) + i20(1) + i20(0) + i20(0)]
    for i in range(0, 36, 8):
        out.append("".join(f20(c) for c in cm[i:i + 8]))
    tissues = [  # mid, title, density g/mm^3, PR, (mu' MPa, alpha), G0 MPa, g_i, beta_i 1/ms
        (2, "adipose", 0.92e-3, 0.49998999939996397, [(0.0004, 5.0)], 0.01,
         [0.4, 0.2, 0.15, 0.1, 0.05], [1.0, 0.1, 0.01, 0.001, 0.0001]),
        (3, "muscle", 1.04e-3, 0.4999994999968333,
         [(0.000336589565210738, 7.0), (-5.4137232324563e-11, -20.0)],
         0.5 * (0.0067317913042147619 * 7.0 + 1.0827446464912613e-09 * 20.0),
         [0.45, 0.2, 0.15, 0.1, 0.05], [1.0, 0.1, 0.01, 0.001, 0.0001])]
    for mid, title, ro, pr, terms, g0, g, beta in tissues:
        out += ["*MAT_OGDEN_RUBBER_TITLE", title,
                i20(mid) + f20(ro * KG) + f20(pr) + i20(0) + i20(len(g)),
                "".join(f20(m * GPA) for m, _ in terms) + f20(0.0) * (8 - len(terms)),
                "".join(f20(a) for _, a in terms) + f20(0.0) * (8 - len(terms))]
        out += [f20(gi * g0 * GPA) + f20(b) for gi, b in zip(g, beta)]
    out += ["*MAT_RIGID_TITLE", "impactor steel", i20(4) + f20(7.8e-6) + f20(210.0) + f20(0.3),
            f20(1.0) + i20(4) + i20(7), "*END"]
    open(path, "w").write("\n".join(out) + "\n")


def node_id(i, j, k, nx):
    """Node ids with gaps: a block of 10,000 per plane, 1,000,000 up."""
    return 1000000 + 10000 * k + (nx + 1) * j + i + 1 if nx < 99 else \
        1000000 + (nx + 1) ** 2 * k + (nx + 1) * j + i + 1


def write_mesh(folder, nx, ny, layer_cells):
    heights = [0.0]  # z of each node plane, from the bone up
    for (name, thickness, _), n in reversed(list(zip(LAYERS, layer_cells))):
        heights += [heights[-1] + thickness * (c + 1) / n for c in range(n)]
    top = heights[-1]
    xs = [-SIZE_MM / 2 + SIZE_MM * i / nx for i in range(nx + 1)]
    ys = [-SIZE_MM / 2 + SIZE_MM * j / ny for j in range(ny + 1)]
    with open(os.path.join(folder, "nodes.k"), "w") as f:
        f.write("*KEYWORD\n*NODE\n")
        for k, z in enumerate(heights):
            for j, y in enumerate(ys):
                f.write("".join(i20(node_id(i, j, k, nx)) + f20(x) + f20(y) + f20(z) + i20(0)
                                + i20(0) + "\n" for i, x in enumerate(xs)))
        f.write("*END\n")
    k0 = 0
    pid = {"muscle": 3, "adipose": 2, "skin": 1}
    for (name, _, _), n in reversed(list(zip(LAYERS, layer_cells))):
        first = 1000000 * (pid[name] + 1)  # element ids by part: 2M, 3M, 4M
        two_line = name == "muscle"
        with open(os.path.join(folder, name + ".k"), "w") as f:
            f.write("*KEYWORD\n$ %s solids%s\n*ELEMENT_SOLID\n"
                    % (name, ", two-line form" if two_line else ""))
            eid = first
            for k in range(k0, k0 + n):
                for j in range(ny):
                    for i in range(nx):
                        nodes = [node_id(i, j, k, nx), node_id(i + 1, j, k, nx),
                                 node_id(i + 1, j + 1, k, nx), node_id(i, j + 1, k, nx),
                                 node_id(i, j, k + 1, nx), node_id(i + 1, j, k + 1, nx),
                                 node_id(i + 1, j + 1, k + 1, nx), node_id(i, j + 1, k + 1, nx)]
                        eid += 1 if (i + j) % 7 else 3  # gaps in the numbering
                        if two_line:
                            f.write(i20(eid) + i20(pid[name]) + "\n"
                                    + "".join(i20(x) for x in nodes) + "\n")
                        else:
                            f.write(i20(eid) + i20(pid[name]) + "".join(i20(x) for x in nodes)
                                    + "\n")
            f.write("*END\n")
        k0 += n
    return heights, xs, ys, top


def write_impactor(folder, top):
    """A lower hemisphere of shells, 12 rings x 36 segments, above the skin's centre."""
    centre = top + GAP_MM + RADIUS_MM + 0.05  # the shell's contact surface half a thickness out
    rings, segments = 12, 36
    lines = ["*KEYWORD", "*NODE"]
    nid = 9000000
    for a in range(rings + 1):
        theta = math.pi / 2 * (1 + a / rings)  # the equator down to the pole
        for b in range(segments if a < rings else 1):
            phi = 2 * math.pi * b / segments
            x = (RADIUS_MM * math.sin(theta) * math.cos(phi),
                 RADIUS_MM * math.sin(theta) * math.sin(phi),
                 centre + RADIUS_MM * math.cos(theta))
            nid += 1
            lines.append(i20(nid) + f20(x[0]) + f20(x[1]) + f20(x[2]) + i20(0) + i20(0))
    lines.append("*ELEMENT_SHELL")
    eid = 9000000
    for a in range(rings):
        for b in range(segments):
            p = 9000001 + a * segments
            n1, n2 = p + b, p + (b + 1) % segments
            if a + 1 < rings:
                n3, n4 = p + segments + (b + 1) % segments, p + segments + b
            else:
                n3 = n4 = 9000001 + rings * segments  # the pole: triangles
            eid += 1
            lines.append(i20(eid) + i20(4) + i20(n1) + i20(n2) + i20(n3) + i20(n4))
    lines.append("*END")
    open(os.path.join(folder, "impactor.k"), "w").write("\n".join(lines) + "\n")


def set_lines(sid, title, ids):
    out = ["*SET_NODE_LIST_TITLE", title, i20(sid)]
    for i in range(0, len(ids), 8):
        out.append("".join(i20(x) for x in ids[i:i + 8]))
    return out


def write_main(folder, nx, ny, nz):
    bottom = [node_id(i, j, 0, nx) for j in range(ny + 1) for i in range(nx + 1)]
    x_faces = [node_id(i, j, k, nx) for k in range(1, nz + 1) for j in range(ny + 1)
               for i in (0, nx)]
    y_faces = [node_id(i, j, k, nx) for k in range(1, nz + 1) for j in (0, ny)
               for i in range(nx + 1)]
    main = ["*KEYWORD LONG=Y",
            "$ a region cut out of a body model: skin, adipose, muscle on bone, a 37 mm sphere",
            "$ units: mm, ms, kg, kN, GPa", "*TITLE", "hbm-like region (dermadyn issue 24)",
            "*PARAMETER",
            "R VIMP              " + f20(20.0) + "R MIMP              " + f20(0.04),
            "*INCLUDE", "mesh/nodes.k", "*INCLUDE", "mesh/skin.k", "*INCLUDE", "mesh/adipose.k",
            "*INCLUDE", "mesh/muscle.k", "*INCLUDE", "mesh/impactor.k", "*INCLUDE",
            "materials.k",
            "*CONTROL_TERMINATION", f20(1.0), "*CONTROL_TIMESTEP", f20(0.0) + f20(0.9),
            "*CONTROL_HOURGLASS", i20(3) + f20(0.1), "*CONTROL_BULK_VISCOSITY", f20(1.5) + f20(0.06),
            "*CONTROL_ENERGY", i20(2) + i20(2) + i20(2) + i20(2),
            "*DATABASE_GLSTAT", f20(0.01), "*DATABASE_RCFORC", f20(0.01),
            "*DATABASE_BINARY_D3PLOT", f20(0.0),
            "$ the skin selectively reduced (ELFORM 2), the tissues one-point with stiffness",
            "$ hourglass control (IHQ 5)",
            "*SECTION_SOLID", i20(1) + i20(1), "*SECTION_SOLID", i20(3) + i20(2),
            "*SECTION_SHELL", i20(2) + i20(2),
            f20(0.1) * 4,
            "*HOURGLASS", i20(1) + i20(5) + f20(0.1),
            "$ free format: PID, SECID, MID, EOSID, HGID",
            "*PART", "skin", "1,3,1", "*PART", "adipose", "2,1,2,0,1", "*PART", "muscle",
            "3,1,3,0,1",
            "*PART_INERTIA", "impactor",
            i20(4) + i20(2) + i20(4),
            f20(0.0) + f20(0.0) + f20(0.0) + "&MIMP",
            f20(1e-3) + f20(0.0) + f20(0.0) + f20(1e-3) + f20(0.0) + f20(1e-3),
            f20(0.0) * 3,
            "*INITIAL_VELOCITY_GENERATION", i20(4) + i20(2) + f20(0.0) + f20(0.0) + f20(0.0)
            + "-&VIMP", f20(0.0) * 3]
    main += set_lines(1, "bone", bottom) + set_lines(2, "sides-x", x_faces) \
        + set_lines(3, "sides-y", y_faces)
    main += ["*BOUNDARY_SPC_SET", i20(1) + i20(0) + i20(1) + i20(1) + i20(1),
             "*BOUNDARY_SPC_SET", i20(2) + i20(0) + i20(1) + i20(0) + i20(0),
             "*BOUNDARY_SPC_SET", i20(3) + i20(0) + i20(0) + i20(1) + i20(0),
             "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID", i20(1) + "%-20s" % "skin-impactor",
             i20(1) + i20(4) + i20(3) + i20(3), f20(0.2) + f20(0.2), f20(1.0),
             i20(1) + f20(0.5),
             "*DATABASE_HISTORY_NODE", i20(node_id(nx // 2, ny // 2, nz, nx)),
             "*END"]
    open(os.path.join(folder, "region.k"), "w").write("\n".join(main) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--dermadyn", default="dermadyn", help="the dermadyn program")
    parser.add_argument("--cells", type=int, nargs=3, default=[20, 20, 9],
                        metavar=("NX", "NY", "NZ"), help="elements along x, y and depth")
    a = parser.parse_args()
    nx, ny, nz = a.cells
    share = [l[2] for l in LAYERS]
    layer_cells = [max(1, round(nz * s / sum(share))) for s in share]
    layer_cells[-1] = max(1, nz - sum(layer_cells[:-1]))
    mesh = os.path.join(a.out, "mesh")
    os.makedirs(mesh, exist_ok=True)
    write_materials(os.path.join(a.out, "materials.k"), a.dermadyn)
    _, _, _, top = write_mesh(mesh, nx, ny, layer_cells)
    write_impactor(mesh, top)
    write_main(a.out, nx, ny, sum(layer_cells))
    print("wrote %s/region.k: %d solids in 3 parts, a rigid sphere, mm-ms-kg-kN-GPa"
          % (a.out, nx * ny * sum(layer_cells)))


if __name__ == "__main__":
    main()
