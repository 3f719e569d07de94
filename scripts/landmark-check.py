#!/usr/bin/env python3
"""scripts/landmark-check.py LANDMARKS.json MESH.obj [--markers OUT.obj] [--crop NAME:RADIUS]

Checks a Mien landmarks file (resources/landmarks/*.json, format "mien-landmarks" 1) against the
mesh it describes, with plain Python (no numpy):

- the format, the topology's vertex and triangle counts (polygons fan-triangulated, as Mien's OBJ
  importer does), every landmark name known, required ones present, in the canonical order,
  indices in range and distinct;
- the frame: the subject's left (from the pairs), up (menton to forehead) and forward (left x up);
  the nose must lie forward of the eyes' outer corners, so a file with left and right swapped
  fails; the axes are reported ("subject's left is +x");
- symmetry: midline landmarks on the midline plane, each left landmark mirrored onto its right
  partner, within a tolerance (a fraction of the nasion-menton distance);
- the midline profile: the landmarks in order from crown to neck; nose_tip the most forward
  midline vertex, nasion the deepest between glabella and nose tip, glabella the most forward
  between nasion and forehead, chin the most forward below the lower lip's sulcus, menton below
  and behind the chin with its normal pointing down, subnasale and the lips' outer points near
  their profile's extremes, crown the top of the mesh;
- the pairs: brows above the eyes, inner corners nearer the midline than outer ones, lids between
  the corners, the ala and mouth corner where they belong, cheekbone below the outer corner, jaw
  angle below the ear and behind the mouth corner, ear behind the eye;
- "openings": each a closed chain of mesh edges (consecutive indices share an edge, last-first
  too), no vertex twice; whether its edges are boundary edges of the mesh or of their material;
- "parts": index ranges inside the mesh, disjoint, and which OBJ materials they hold.

With --markers it writes OUT.obj (and OUT.mtl): the mesh (its materials grey) plus a small
coloured marker at each landmark: octahedra on the midline and the subject's left, cubes on the
right; red midline, yellow brows, cyan eyes, magenta nose and mouth, orange cheek, jaw and ear;
tiny white cubes along the openings. --crop NAME:RADIUS keeps only the faces within RADIUS of
that landmark (a close-up for `mien render`). Exits 1 if any check fails.
"""

import argparse
import collections
import json
import math
import sys

MIDLINE = ["crown", "forehead", "glabella", "nasion", "nose_tip", "subnasale", "upper_lip_outer",
           "upper_lip_inner", "lower_lip_inner", "lower_lip_outer", "chin", "menton", "neck"]
PAIRED = ["brow_inner", "brow_middle", "brow_outer", "eye_inner", "eye_outer", "upper_lid",
          "lower_lid", "ala", "mouth_corner", "cheekbone", "jaw_angle", "ear"]
ORDER = MIDLINE + [side + "_" + p for p in PAIRED for side in ("left", "right")]
OPTIONAL = {"crown", "neck", "left_ear", "right_ear"}
GROUP = {"brow_inner": "brow", "brow_middle": "brow", "brow_outer": "brow",
         "eye_inner": "eye", "eye_outer": "eye", "upper_lid": "eye", "lower_lid": "eye",
         "ala": "nose_mouth", "mouth_corner": "nose_mouth",
         "cheekbone": "cheek_jaw_ear", "jaw_angle": "cheek_jaw_ear", "ear": "cheek_jaw_ear"}
COLOUR = {"midline": (0.9, 0.1, 0.1), "brow": (1.0, 0.85, 0.0), "eye": (0.0, 0.85, 0.9),
          "nose_mouth": (0.9, 0.0, 0.9), "cheek_jaw_ear": (1.0, 0.5, 0.0),
          "opening": (1.0, 1.0, 1.0)}
SIZE = {"midline": 0.02, "brow": 0.016, "eye": 0.015, "nose_mouth": 0.013,
        "cheek_jaw_ear": 0.024, "opening": 0.003}  # times the nasion-menton distance


def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def add(a, b): return (a[0] + b[0], a[1] + b[1], a[2] + b[2])
def mul(a, s): return (a[0] * s, a[1] * s, a[2] * s)
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def norm(a): return math.sqrt(dot(a, a))
def unit(a):
    n = norm(a)
    return mul(a, 1.0 / n) if n > 0 else a


class Report:
    def __init__(self):
        self.failures = 0

    def check(self, ok, what):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            self.failures += 1
        return ok

    def note(self, what):
        print("      " + what)


def load_obj(path):
    vertices, faces, materials, header = [], [], [], []
    material = None
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                p = line.split()
                vertices.append((float(p[1]), float(p[2]), float(p[3])))
            elif line.startswith("usemtl"):
                material = line.split()[1]
            elif line.startswith("f "):
                idx = []
                for t in line.split()[1:]:
                    i = int(t.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(vertices) + i)
                faces.append(idx)
                materials.append(material)
    return vertices, faces, materials


def vertex_normals(vertices, faces):
    acc = [(0.0, 0.0, 0.0)] * len(vertices)
    acc = [list(a) for a in acc]
    for f in faces:
        for t in range(1, len(f) - 1):
            n = cross(sub(vertices[f[t]], vertices[f[0]]), sub(vertices[f[t + 1]], vertices[f[0]]))
            for i in (f[0], f[t], f[t + 1]):
                for k in range(3):
                    acc[i][k] += n[k]
    return [unit(tuple(a)) for a in acc]


def edge_counts(faces, materials=None, only=None):
    count = collections.Counter()
    for f, m in zip(faces, materials or [None] * len(faces)):
        if only is not None and m != only:
            continue
        for i in range(len(f)):
            a, b = f[i], f[(i + 1) % len(f)]
            count[(min(a, b), max(a, b))] += 1
    return count


def component_of(start, faces):
    adjacency = collections.defaultdict(set)
    for f in faces:
        for i in range(len(f)):
            adjacency[f[i]].add(f[(i + 1) % len(f)])
            adjacency[f[(i + 1) % len(f)]].add(f[i])
    seen, stack = {start}, [start]
    while stack:
        for j in adjacency[stack.pop()]:
            if j not in seen:
                seen.add(j)
                stack.append(j)
    return seen


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("landmarks")
    ap.add_argument("mesh")
    ap.add_argument("--markers", help="write the mesh with landmark markers to this OBJ")
    ap.add_argument("--crop", help="NAME:RADIUS: the markers' OBJ keeps only faces near NAME")
    ap.add_argument("--tolerance", type=float, default=0.01,
                    help="symmetry tolerance as a fraction of the nasion-menton distance (0.01)")
    args = ap.parse_args()
    r = Report()

    with open(args.landmarks) as f:
        data = json.load(f)
    V, F, M = load_obj(args.mesh)
    n = len(V)
    triangles = sum(len(f) - 2 for f in F)

    # Format and topology.
    r.check(data.get("format") == "mien-landmarks" and data.get("version") == 1,
            'format "mien-landmarks", version 1')
    topo = data.get("topology", {})
    r.check(topo.get("vertices") == n and topo.get("triangles") == triangles,
            "topology %r: %s vertices, %s triangles (mesh: %d, %d)"
            % (topo.get("name"), topo.get("vertices"), topo.get("triangles"), n, triangles))
    L = data.get("landmarks", {})
    names = list(L)
    unknown = [k for k in names if k not in ORDER]
    missing = [k for k in ORDER if k not in L and k not in OPTIONAL]
    r.check(not unknown, "no unknown landmark names" + (": %s" % unknown if unknown else ""))
    r.check(not missing, "every required landmark present" + (": missing %s" % missing if missing else ""))
    absent = [k for k in ORDER if k not in L and k in OPTIONAL]
    if absent:
        r.note("optional landmarks left out: %s" % ", ".join(absent))
    known = [k for k in names if k in ORDER]
    r.check(known == sorted(known, key=ORDER.index), "landmarks in the canonical order")
    bad = [k for k in names if not isinstance(L[k], int) or isinstance(L[k], bool) or not 0 <= L[k] < n]
    r.check(not bad, "indices are integers in [0, %d)" % n + (": %s" % bad if bad else ""))
    dup = [i for i, c in collections.Counter(L.values()).items() if c > 1]
    r.check(not dup, "indices distinct" + (": %s" % dup if dup else ""))
    if bad or missing or unknown:
        print("%d check(s) failed" % r.failures)
        return 1
    P = {k: V[i] for k, i in L.items()}
    normals = vertex_normals(V, F)
    N = {k: normals[i] for k, i in L.items()}
    scale = norm(sub(P["nasion"], P["menton"]))
    tol = args.tolerance * scale
    r.note("scale: nasion-menton %.4g mesh units; tolerance %.4g" % (scale, tol))

    # Frame: the subject's left from the pairs, up from menton to forehead, forward = left x up.
    pairs = [p for p in PAIRED if "left_" + p in P and "right_" + p in P]
    left = unit(mul(
        tuple(sum(sub(P["left_" + p], P["right_" + p])[k] for p in pairs) for k in range(3)), 1.0))
    up = sub(P["forehead"], P["menton"])
    up = unit(sub(up, mul(left, dot(up, left))))
    forward = cross(left, up)
    def axis(d):
        k = max(range(3), key=lambda k: abs(d[k]))
        return "%s%s (%.3f)" % ("+" if d[k] > 0 else "-", "xyz"[k], abs(d[k]))
    r.note("subject's left %s, up %s, forward %s" % (axis(left), axis(up), axis(forward)))
    outer_mid = mul(add(P["left_eye_outer"], P["right_eye_outer"]), 0.5)
    if not r.check(dot(sub(P["nose_tip"], outer_mid), forward) > 0.05 * scale,
                   "the nose is forward of the eyes' outer corners with left = the subject's left "
                   "(left x up points forward)"):
        print("%d check(s) failed (left and right swapped, or up reversed: the rest is not checked)" % r.failures)
        return 1
    centre = mul(tuple(sum(add(P["left_" + p], P["right_" + p])[k] for p in pairs) for k in range(3)),
                 0.5 / len(pairs))

    def lateral(p): return dot(sub(p, centre), left)
    def height(p): return dot(sub(p, centre), up)
    def front(p): return dot(sub(p, centre), forward)
    def mirror(p): return sub(p, mul(left, 2 * lateral(p)))

    # Symmetry.
    worst = max((abs(lateral(P[k])), k) for k in MIDLINE if k in P)
    r.check(worst[0] <= tol, "midline landmarks on the midline plane (worst %s, %.3g)" % (worst[1], worst[0]))
    worst = max((norm(sub(mirror(P["left_" + p]), P["right_" + p])), p) for p in pairs)
    r.check(worst[0] <= 2 * tol, "left landmarks mirror onto the right ones (worst %s, %.3g)" % (worst[1], worst[0]))
    for p in pairs:
        r.check(lateral(P["left_" + p]) > 0 > lateral(P["right_" + p]), "left_%s on the left, right_%s on the right" % (p, p))

    # The midline profile.
    present = [k for k in MIDLINE if k in P]
    seq = ["%s %.3g" % (k, height(P[k])) for k in present]
    ok = all(height(P[a]) > height(P[b]) - (tol if (a, b) == ("upper_lip_inner", "lower_lip_inner") else 0)
             for a, b in zip(present, present[1:]))
    r.check(ok, "midline landmarks in order from top to bottom: " + ", ".join(seq))
    # The profile: vertices near the midline plane, facing forward more than back, in the part
    # (OBJ material) of the nose tip's faces, connected to it (so not the mouth's socket nor the
    # back of the head).
    tip_material = next(m for f, m in zip(F, M) if L["nose_tip"] in f)
    skin = component_of(L["nose_tip"], [f for f, m in zip(F, M) if m == tip_material])
    mid = [i for i in skin if abs(lateral(V[i])) <= tol and dot(normals[i], forward) > -0.3]

    def extreme(name, lo, hi, sense, slack):
        band = [i for i in mid if min(lo, hi) <= height(V[i]) <= max(lo, hi)]
        best = max(band, key=lambda i: sense * front(V[i]))
        gap = sense * (front(V[best]) - front(P[name]))
        r.check(gap <= slack, "%s is the %s midline vertex between heights %.3g and %.3g, within %.3g "
                "(the extreme is %d, %.3g away)" % (name, "most forward" if sense > 0 else "deepest",
                                                   lo, hi, slack, best, gap))
    hP = {k: height(P[k]) for k in P}
    extreme("nose_tip", hP["upper_lip_outer"], hP["nasion"], 1, 1e-3 * scale)
    extreme("nasion", hP["nose_tip"] + 0.3 * (hP["nasion"] - hP["nose_tip"]), hP["glabella"], -1, 1e-3 * scale)
    extreme("glabella", hP["nasion"], hP["forehead"], 1, 1e-3 * scale)
    extreme("chin", hP["menton"], hP["chin"] + 0.5 * (hP["lower_lip_outer"] - hP["chin"]), 1, 1e-3 * scale)
    extreme("subnasale", hP["upper_lip_outer"], hP["subnasale"] + 0.5 * (hP["nose_tip"] - hP["subnasale"]), -1, 0.02 * scale)
    extreme("upper_lip_outer", hP["upper_lip_inner"], hP["subnasale"], 1, 0.02 * scale)
    extreme("lower_lip_outer", hP["chin"] + 0.5 * (hP["lower_lip_outer"] - hP["chin"]), hP["lower_lip_inner"], 1, 0.02 * scale)
    r.check(front(P["subnasale"]) < front(P["nose_tip"]) - 0.05 * scale
            and front(P["subnasale"]) < front(P["upper_lip_outer"]) + 0.02 * scale,
            "subnasale behind the nose tip, and not in front of the upper lip by more than 0.02 of the scale")
    r.check(front(P["menton"]) < front(P["chin"]) and -dot(N["menton"], up) > 0.5,
            "menton below and behind the chin, its normal pointing down (%.2f)" % -dot(N["menton"], up))
    lower = [i for i in mid if front(V[i]) >= front(P["menton"]) and height(V[i]) < hP["menton"] - 1e-3 * scale
             and height(V[i]) > hP["menton"] - 0.5 * scale and norm(sub(V[i], P["chin"])) < 0.5 * scale]
    r.check(not lower, "no midline vertex of the chin in front of the menton is lower" +
            (" (%s)" % lower[:5] if lower else ""))
    if "crown" in P:
        top = max(range(n), key=lambda i: height(V[i]))
        r.check(height(V[top]) - hP["crown"] <= 0.01 * scale, "crown is the top of the mesh (top vertex %d)" % top)
    if "neck" in P:
        r.check(front(P["neck"]) < front(P["chin"]) and hP["neck"] < hP["menton"], "neck below and behind the chin")

    # The pairs (checked on the left; the right mirrors it).
    def Lp(p): return P["left_" + p]
    r.check(lateral(Lp("eye_inner")) < lateral(Lp("eye_outer")), "eye_inner nearer the midline than eye_outer")
    for p in ("upper_lid", "lower_lid", "brow_middle"):
        r.check(lateral(Lp("eye_inner")) < lateral(Lp(p)) < lateral(Lp("eye_outer")), "%s between the eye's corners (across)" % p)
    lo_c = min(height(Lp("eye_inner")), height(Lp("eye_outer")))
    hi_c = max(height(Lp("eye_inner")), height(Lp("eye_outer")))
    r.check(height(Lp("upper_lid")) > hi_c and height(Lp("lower_lid")) < lo_c, "upper_lid above both corners, lower_lid below")
    r.check(lateral(Lp("brow_inner")) < lateral(Lp("brow_middle")) < lateral(Lp("brow_outer")), "brow inner, middle, outer from the midline out")
    r.check(min(height(Lp(b)) for b in ("brow_inner", "brow_middle")) > height(Lp("upper_lid")) and height(Lp("brow_outer")) > hi_c,
            "brows above the eye")
    r.check(height(Lp("brow_middle")) >= max(height(Lp("brow_inner")), height(Lp("brow_outer"))) - tol,
            "brow_middle is the top of the arch")
    r.check(height(Lp("ala")) < height(P["nasion"]) and height(Lp("ala")) > hP["upper_lip_outer"]
            and 0 < lateral(Lp("ala")) < lateral(Lp("eye_outer")), "ala beside the nose, between nasion and upper lip")
    r.check(hP["lower_lip_outer"] < height(Lp("mouth_corner")) < hP["upper_lip_outer"]
            and lateral(Lp("mouth_corner")) > lateral(Lp("ala")) * 0.8, "mouth_corner level with the lips, beside them")
    r.check(height(Lp("cheekbone")) < lo_c and height(Lp("cheekbone")) > height(Lp("mouth_corner"))
            and lateral(Lp("cheekbone")) > lateral(Lp("eye_inner")), "cheekbone below the eye, above the mouth corner")
    r.check(height(Lp("jaw_angle")) < height(Lp("ala")) and front(Lp("jaw_angle")) < front(Lp("mouth_corner"))
            and lateral(Lp("jaw_angle")) > lateral(Lp("mouth_corner")), "jaw_angle below the nose, behind and outside the mouth corner")
    if "left_ear" in P:
        r.check(front(Lp("ear")) < front(Lp("eye_outer")) and lateral(Lp("ear")) > lateral(Lp("eye_outer"))
                and height(Lp("ear")) > height(Lp("jaw_angle")) and front(Lp("ear")) < front(Lp("jaw_angle")) + 0.1 * scale,
                "ear behind and outside the eye, above the jaw angle")

    # Openings.
    all_edges = edge_counts(F)
    for name, loop in data.get("openings", {}).items():
        pairs_e = [(loop[i], loop[(i + 1) % len(loop)]) for i in range(len(loop))]
        missing_e = [e for e in pairs_e if (min(e), max(e)) not in all_edges]
        r.check(len(loop) >= 3 and len(set(loop)) == len(loop) and not missing_e,
                "opening %s: a closed chain of %d mesh edges, no vertex twice" % (name, len(loop))
                + (" (not edges: %s)" % missing_e[:5] if missing_e else ""))
        bnd = sum(1 for a, b in pairs_e if all_edges[(min(a, b), max(a, b))] == 1)
        mats = collections.Counter()
        for f, m in zip(F, M):
            for i in range(len(f)):
                a, b = f[i], f[(i + 1) % len(f)]
                if (a, b) in pairs_e or (b, a) in pairs_e:
                    mats[m] += 1
        by_mat = {}
        for m in mats:
            ec = edge_counts(F, M, m)
            by_mat[m] = sum(1 for a, b in pairs_e if ec[(min(a, b), max(a, b))] == 1)
        r.note("%s: %d of %d edges on the mesh's boundary; on the boundary of material: %s; "
               "centre height %.3g, lateral %.3g" % (name, bnd, len(loop), by_mat,
                                                    sum(height(V[i]) for i in loop) / len(loop),
                                                    sum(lateral(V[i]) for i in loop) / len(loop)))
        on = [k for k in L if L[k] in loop]
        r.note("%s holds the landmarks: %s" % (name, ", ".join(on) or "none"))
        if name in ("left_eye", "right_eye"):
            side = name.split("_")[0]
            r.check(lateral(V[loop[0]]) * (1 if side == "left" else -1) > 0, "%s lies on the subject's %s" % (name, side))

    # Parts.
    spans = []
    for name, span in data.get("parts", {}).items():
        ok = (isinstance(span, list) and len(span) == 2 and all(isinstance(x, int) for x in span)
              and 0 <= span[0] <= span[1] < n)
        r.check(ok, "part %s: index range %s inside the mesh" % (name, span))
        if not ok:
            continue
        spans.append((name, span))
        inside = collections.Counter()
        crossing = 0
        for f, m in zip(F, M):
            k = sum(1 for i in f if span[0] <= i <= span[1])
            if k == len(f):
                inside[m] += 1
            elif k:
                crossing += 1
        used = {i for f in F for i in f if span[0] <= i <= span[1]}
        xs = [lateral(V[i]) for i in range(span[0], span[1] + 1)]
        r.note("%s: %d vertices (%d in faces), faces by material %s, %d faces cross its edge; "
               "lateral %.3g..%.3g, height %.3g..%.3g" % (name, span[1] - span[0] + 1, len(used), dict(inside), crossing,
                                                        min(xs), max(xs),
                                                        min(height(V[i]) for i in range(span[0], span[1] + 1)),
                                                        max(height(V[i]) for i in range(span[0], span[1] + 1))))
        if name.startswith("left_") or name.startswith("right_"):
            sign = 1 if name.startswith("left_") else -1
            r.check(min(x * sign for x in xs) > 0, "part %s lies on the subject's %s" % (name, name.split("_")[0]))
    nested = {("teeth", "upper_teeth"), ("teeth", "lower_teeth")}
    for a, sa in spans:
        for b, sb in spans:
            if a < b and (a, b) not in nested and (b, a) not in nested and not (sa[1] < sb[0] or sb[1] < sa[0]):
                r.check(False, "parts %s and %s overlap" % (a, b))

    if args.markers:
        write_markers(args, data, V, F, M, P, L, left, up, forward, scale)
    print("%d check(s) failed" % r.failures if r.failures else "all checks passed")
    return 1 if r.failures else 0


def write_markers(args, data, V, F, M, P, L, left, up, forward, scale):
    keep = None
    if args.crop:
        name, radius = args.crop.rsplit(":", 1)
        c, rad = P[name], float(radius)
        keep = lambda p: norm(sub(p, c)) <= rad
    out_v = list(V)
    out_f = []
    for f, m in zip(F, M):
        if keep is None or all(keep(V[i]) for i in f):
            out_f.append((m or "mesh", f))

    def solid(centre, radius, material, cube):
        base = len(out_v)
        if cube:
            for dx in (-1, 1):
                for dy in (-1, 1):
                    for dz in (-1, 1):
                        out_v.append(add(centre, add(mul(left, dx * radius), add(mul(up, dy * radius), mul(forward, dz * radius)))))
            quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
            for q in quads:
                out_f.append((material, [base + q[0], base + q[1], base + q[2], base + q[3]]))
        else:
            for d in (left, mul(left, -1), up, mul(up, -1), forward, mul(forward, -1)):
                out_v.append(add(centre, mul(d, radius * 1.3)))
            for a in (0, 1):
                for b in (2, 3):
                    for c in (4, 5):
                        tri = [base + a, base + b, base + c]
                        if (a + b + c) % 2 == 1:  # an odd number of negative axes: flip, so the winding stays outward
                            tri = [tri[0], tri[2], tri[1]]
                        out_f.append((material, tri))

    for name, i in L.items():
        if keep is not None and not keep(V[i]):
            continue
        base = name.split("_", 1)[1] if name.startswith(("left_", "right_")) else None
        group = GROUP[base] if base else "midline"
        solid(V[i], SIZE[group] * scale, "lm_" + group, name.startswith("right_"))
    for loop in data.get("openings", {}).values():
        for i in loop:
            if keep is None or keep(V[i]):
                solid(V[i], SIZE["opening"] * scale, "lm_opening", True)

    mtl = args.markers[:-4] + ".mtl" if args.markers.endswith(".obj") else args.markers + ".mtl"
    used = sorted({m for m, _ in out_f})
    with open(mtl, "w") as f:
        for m in used:
            rgb = COLOUR[m[3:]] if m.startswith("lm_") else (0.78, 0.76, 0.74)
            f.write("newmtl %s\nKd %.3f %.3f %.3f\n" % (m, *rgb))
    with open(args.markers, "w") as f:
        f.write("# %s with markers at the landmarks of %s\n" % (args.mesh, args.landmarks))
        f.write("mtllib %s\n" % mtl.rsplit("/", 1)[-1])
        for v in out_v:
            f.write("v %.6f %.6f %.6f\n" % v)
        current = None
        for m, face in out_f:
            if m != current:
                f.write("usemtl %s\n" % m)
                current = m
            f.write("f %s\n" % " ".join(str(i + 1) for i in face))
    print("wrote %s (%d vertices, %d faces) and %s" % (args.markers, len(out_v), len(out_f), mtl))


if __name__ == "__main__":
    sys.exit(main())
