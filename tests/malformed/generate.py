#!/usr/bin/env python3
"""Writes the malformed inputs of the table-driven CLI test: DIR/files/ and DIR/cases.txt.

Usage: tests/malformed/generate.py tests/malformed   (then commit both; see README.md)
"""
import os, struct, sys
out = sys.argv[1]
F = os.path.join(out, "files")
os.makedirs(F, exist_ok=True)
cases = []
def w(name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(F, name), mode) as f: f.write(data)
def case(name, expect, args): cases.append((name, expect, args))

def pcd_header(fields="x y z", size="4 4 4", typ="F F F", count="1 1 1", width=3, height=1, points=None, data="ascii"):
    points = width*height if points is None else points
    return (f"# .PCD v0.7\nVERSION 0.7\nFIELDS {fields}\nSIZE {size}\nTYPE {typ}\nCOUNT {count}\n"
            f"WIDTH {width}\nHEIGHT {height}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {points}\nDATA {data}\n")
good3 = "1 2 3\n4 5 6\n7 8 9\n"
w("good.pcd", pcd_header() + good3)
REG = "register --cloud a={f} --cloud b=good.pcd --out out"
def cloud(name, data, expect):
    w(name, data); case("cloud_" + name.replace(".", "_"), expect, REG.format(f=name))

cloud("fewer_points.pcd", pcd_header(width=5) + good3, "fewer_points.pcd")
cloud("words.pcd", pcd_header() + "1 2 3\n4 five 6\n7 8 9\n", "words.pcd")
cloud("bogus_size.pcd", pcd_header(size="3 4 4") + good3, "SIZE")
cloud("count_zero.pcd", pcd_header(count="0 1 1") + good3, "COUNT")
cloud("no_xyz.pcd", pcd_header(fields="a b c") + good3, "no_xyz.pcd")
cloud("x_uint.pcd", pcd_header(typ="U F F") + good3, "x")
cloud("binary_short.pcd", (pcd_header(width=1000, data="binary")).encode() + b"\0" * 100, "binary_short.pcd")
comp = pcd_header(width=1000000, data="binary_compressed").encode() + struct.pack("<II", 20, 12000000) + b"\0"*20
cloud("compressed_lie.pcd", comp, "compressed_lie.pcd")
cloud("huge_points.pcd", pcd_header(width=1000000000, data="binary").encode() + b"\0"*64, "huge_points.pcd")
cloud("far.pcd", pcd_header() + "1 2 3\n1e30 5 6\n7 8 9\n", "far.pcd")
cloud("wh_mismatch.pcd", pcd_header(width=3, height=2, points=3) + good3, "HEIGHT")
cloud("empty.pcd", "", "empty.pcd")
cloud("garbage.pcd", "hello world\n", "garbage.pcd")
cloud("nan_only.pcd", pcd_header() + "nan nan nan\nnan nan nan\nnan nan nan\n", "nan_only.pcd")
cloud("negative_points.pcd", pcd_header(width=-3, points=-3) + good3, "negative_points.pcd")
cloud("size_type_mismatch.pcd", pcd_header(size="8 4 4", typ="U F F") + good3, "x")

def ply(props="property float x\nproperty float y\nproperty float z\n", n=3, fmt="ascii", extra="", end=True):
    return (f"ply\nformat {fmt} 1.0\nelement vertex {n}\n{props}{extra}" + ("end_header\n" if end else ""))
cloud("x_list.ply", ply(props="property list uchar float x\nproperty float y\nproperty float z\n") + "1 1 2 3\n" * 3, "x")
cloud("x_char.ply", ply(props="property char x\nproperty float y\nproperty float z\n") + good3, "x")
cloud("no_xyz.ply", ply(props="property float a\nproperty float b\n") + "1 2\n3 4\n5 6\n", "no_xyz.ply")
cloud("no_end_header.ply", ply(end=False) + good3, "end_header")
cloud("huge_vertices.ply", ply(n=1000000000, fmt="binary_little_endian").encode() + b"\0"*24, "huge_vertices.ply")
cloud("binary_short.ply", ply(n=1000, fmt="binary_little_endian").encode() + b"\0"*24, "binary_short.ply")
cloud("words.ply", ply() + "1 2 3\n4 x 6\n7 8 9\n", "words.ply")
cloud("far.ply", ply() + "1 2 3\n4 -1e30 6\n7 8 9\n", "far.ply")
cloud("bad_format.ply", ply(fmt="binary_middle_endian") + good3, "format")
cloud("fewer.ply", ply(n=10) + good3, "fewer.ply")
case("cloud_missing_file", "missing.pcd", REG.format(f="missing.pcd"))
os.makedirs(os.path.join(F, "adir.pcd"), exist_ok=True); w("adir.pcd/keep", "")
case("cloud_directory", "adir.pcd", REG.format(f="adir.pcd"))
w("points.xyz", good3); case("cloud_wrong_extension", "points.xyz", REG.format(f="points.xyz"))

# Meshes, through `scene info`.
INFO = "scene info {f}"
def mesh(name, data, expect):
    w(name, data); case("mesh_" + name.replace(".", "_"), expect, INFO.format(f=name))
tri_ply = ply() .replace("element vertex 3\n", "element vertex 3\n") 
def mply(nv=3, nf=1, fmt="ascii", end=True):
    return (f"ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\n"
            f"element face {nf}\nproperty list uchar int vertex_indices\n" + ("end_header\n" if end else ""))
mesh("no_end_header.ply", mply(end=False) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "end_header")
mesh("face_missing_vertex.ply", mply() + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "face_missing_vertex.ply")
mesh("truncated.ply", mply(nv=3, nf=5, fmt="binary_little_endian").encode() + struct.pack("<9f", 0,0,0,1,0,0,0,1,0) + b"\x03", "truncated.ply")
mesh("huge_faces.ply", mply(nv=3, nf=1000000000, fmt="binary_little_endian").encode() + b"\0"*40, "huge_faces.ply")
mesh("face_missing_vertex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "face_missing_vertex.obj")
mesh("face_zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "face_zero_index.obj")
mesh("truncated.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 1 1", "truncated.obj")
mesh("words.obj", "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n", "words.obj")
mesh("no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no_faces.obj")
mesh("far.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n", "far.obj")
stl_tri = struct.pack("<12fH", 0,0,1, 0,0,0, 1,0,0, 0,1,0, 0)
mesh("truncated.stl", b"\0"*80 + struct.pack("<I", 1000) + stl_tri * 2, "truncated.stl")
mesh("huge.stl", b"\0"*80 + struct.pack("<I", 4000000000) + stl_tri, "huge.stl")
mesh("truncated_ascii.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n", "truncated_ascii.stl")
mesh("header_only.stl", b"\0"*40, "header_only.stl")
mesh("truncated.off", "OFF\n8 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n", "truncated.off")
mesh("face_missing_vertex.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", "face_missing_vertex.off")
mesh("huge.off", "OFF\n1000000000 1000000000 0\n0 0 0\n", "huge.off")
mesh("words.off", "OFF\n3 1 0\n0 0 0\n1 a 0\n0 1 0\n3 0 1 2\n", "words.off")
mesh("no_counts.off", "OFF\n", "no_counts.off")
mesh("counts_on_magic_line.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "on line 2")
mesh("face_with_extra_words.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n", "alone on its line")
mesh("comment_in_data.off", "OFF\n3 1 0\n# the vertices\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "no comment")
mesh("empty.obj", "", "empty.obj")
quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
mesh("one_bad_face.obj", quad + "f 1 2 3\nf 1 3 4\nf 1 4 12\n", "one_bad_face.obj")
mesh("one_bad_face.ply", mply(nv=4, nf=3) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n3 0 3 9\n", "one_bad_face.ply")
mesh("one_bad_face.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n3 0 3 4\n", "one_bad_face.off")
mesh("cut_vertex.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1\n0 1 0\n3 0 1 2\n3 0 2 3\n", "cut_vertex.off")
facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
mesh("second_facet_cut.stl", "solid t\n" + facet + "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n", "second_facet_cut.stl")
mesh("two_of_three.stl", b"\0"*80 + struct.pack("<I", 3) + stl_tri * 2, "two_of_three.stl")
bin_ply = mply(nv=4, nf=2, fmt="binary_little_endian").encode() + struct.pack("<12f", 0,0,0,1,0,0,1,1,0,0,1,0) + struct.pack("<B3i", 3, 0, 1, 2) + struct.pack("<B3i", 3, 0, 2, 40)
mesh("binary_bad_index.ply", bin_ply, "binary_bad_index.ply")
mesh("far_vertex.off", "OFF\n3 1 0\n0 0 0\n2e6 0 0\n0 1 0\n3 0 1 2\n", "far_vertex.off")
mesh("obj_text_index.obj", quad + "f 1 2 three\n", "obj_text_index.obj")

# Experiments, through `run`.
RUN = "run {f} --out out"
def exp(name, text, expect):
    w(name, text); case("exp_" + name.replace(".", "_"), expect, RUN.format(f=name))
def sensors(top="model: vlp16", extra=""):
    return ("sensors:\n  - {name: top, " + top + ", xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]" + extra + "}\n"
            "  - {name: front, model: livox_mid70, xyz_m: [0.7, 0, 1], rpy_deg: [0, 5, 0]}\n")
w("long_livox.yaml", "pattern: risley\ndensity: dense\nprisms:\n  - {deviation_deg: 17.6, rate_hz: 121.3}\n  - {deviation_deg: 17.6, rate_hz: -78.9}\nintegration_time_s: 1.0e6\n")
exp("integration_huge.yaml", "sensors:\n  - {name: top, model: long_livox.yaml, xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]}\n  - {name: front, model: livox_mid70, xyz_m: [0.7, 0, 1], rpy_deg: [0, 5, 0]}\n", "integration_time_s")
w("wide_spin.yaml", "pattern: spinning\ndensity: sparse\nelevations_from: {min_deg: -15, max_deg: 15, count: 16}\ncolumns: 2000000000\nperiod_s: 0.1\n")
exp("columns_huge.yaml", "sensors:\n  - {name: top, model: wide_spin.yaml, xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]}\n  - {name: front, model: livox_mid70, xyz_m: [0.7, 0, 1], rpy_deg: [0, 5, 0]}\n", "columns")
w("many_lasers.yaml", "pattern: spinning\ndensity: sparse\nelevations_from: {min_deg: -15, max_deg: 15, count: 100000000}\ncolumns: 1800\nperiod_s: 0.1\n")
exp("lasers_huge.yaml", "sensors:\n  - {name: top, model: many_lasers.yaml, xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]}\n  - {name: front, model: livox_mid70, xyz_m: [0.7, 0, 1], rpy_deg: [0, 5, 0]}\n", "count")
w("fast_rate.yaml", "pattern: risley\ndensity: dense\nprisms:\n  - {deviation_deg: 17.6, rate_hz: 121.3}\n  - {deviation_deg: 17.6, rate_hz: -78.9}\npoint_rate_hz: 1.0e12\nintegration_time_s: 0.1\n")
exp("point_rate_huge.yaml", "sensors:\n  - {name: top, model: fast_rate.yaml, xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]}\n  - {name: front, model: livox_mid70, xyz_m: [0.7, 0, 1], rpy_deg: [0, 5, 0]}\n", "beams per frame")
exp("subrays_huge.yaml", sensors(extra=", physics: {beam_divergence_deg: 0.3, divergence_subrays: 100000000}"), "divergence_subrays")
exp("map_radius_huge.yaml", "evaluation: {map_radius_m: 1.0e6}\n", "map_radius_m")
exp("voxel_tiny.yaml", "pipeline: {voxel_leaf_m: 1.0e-6}\n", "voxel_leaf_m")
exp("ndt_tiny.yaml", "pipeline: {registration: {ndt_resolution_m: 1.0e-5}}\n", "ndt_resolution_m")
exp("xyz_far.yaml", sensors().replace("[0, 0, 1.9]", "[1.0e30, 0, 1.9]"), "xyz_m")
exp("seed_negative.yaml", "seed: -1\n", "seed")
exp("seed_text.yaml", "seed: abc\n", "seed")
exp("seed_huge.yaml", "seed: 99999999999999999999999\n", "seed")
exp("scene_scalar.yaml", "scene: 3\n", "scene")
exp("method_unknown.yaml", "pipeline: {methods: [icp, sift]}\n", "methods")
exp("model_missing.yaml", sensors(top="model: nowhere.yaml"), "nowhere.yaml")
exp("normal_k_huge.yaml", "pipeline: {registration: {normal_k: 1000000000}}\n", "normal_k")
exp("native_k_huge.yaml", "pipeline: {registration: {native: {covariance_k: 100000000}}}\n", "covariance_k")
exp("native_max_k_huge.yaml", "pipeline: {registration: {native: {neighbourhood: spanning, covariance_max_k: 100000000}}}\n", "covariance_max_k")
exp("native_neighbourhood_unknown.yaml", "pipeline: {registration: {native: {neighbourhood: rings}}}\n", "neighbourhood")
exp("prior_in_experiment.yaml", "pipeline: {registration: {convergence: {prior_rotation_sigma_deg: 2}}}\n", "prior_rotation_sigma_deg")
exp("refine_tolerance_zero.yaml", "pipeline: {registration: {convergence: {max_refine_rotation_deg: 0}}}\n", "max_refine_rotation_deg")
exp("azimuth_bin_tiny.yaml", "pipeline: {overlap: {azimuth_bin_deg: 1.0e-9}}\n", "azimuth_bin_deg")
exp("plane_k_huge.yaml", "evaluation: {plane_k: 1000000000}\n", "plane_k")
exp("iterations_huge.yaml", "pipeline: {registration: {max_iterations: 2000000000}}\n", "max_iterations")
exp("query_points_huge.yaml", "evaluation: {map_max_query_points: 2000000000}\n", "map_max_query_points")
exp("no_overlap.yaml", "sensors:\n  - {name: top, model: vlp16, xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]}\n  - {name: front, model: livox_mid70, xyz_m: [0.7, 0, 1], rpy_deg: [0, -90, 0]}\npipeline: {crop: none}\n", "no_overlap.yaml")
exp("crop_unknown.yaml", "pipeline: {crop_boxes: {nobody: {min_m: [0, 0, 0], max_m: [1, 1, 1]}}}\n", "nobody")
w("bad_pattern.csv", "time_s,azimuth_deg,zenith_deg\n0,1,90\n0.1,two,90\n")
exp("pattern_words.yaml", sensors(top="model: bad_pattern.csv"), "bad_pattern.csv")
exp("syntax.yaml", "pipeline: {methods: [icp\n", "syntax.yaml")
exp("tab.yaml", "pipeline:\n\tvoxel_leaf_m: 0.1\n", "tab.yaml")
exp("empty_list.yaml", "sensors: []\n", "sensors")
exp("binary.yaml", b"\x00\x01\x02\xff\xfe", "binary.yaml")
exp("scene_huge.yaml", "scene: {preset: warehouse-empty, length_m: 1.0e7}\n", "length_m")
exp("scene_missing_mesh.yaml", "scene: {path: nowhere.ply}\n", "nowhere.ply")
exp("sigma_negative.yaml", "initial_error: {rotation_sigma_deg: -1}\n", "rotation_sigma_deg")
exp("velocity_text.yaml", "robot: {velocity_mps: fast}\n", "velocity_mps")

# Sweeps.
SWEEP = "sweep {f} --out out"
def sweep(name, text, expect):
    w(name, text); case("sweep_" + name.replace(".", "_"), expect, SWEEP.format(f=name))
sweep("seeds_huge.yaml", "name: s\nexperiment: default\nseeds: 1000000000\n", "seeds")
sweep("samples_huge.yaml", "name: s\nexperiment: default\nseeds: 1\nrandom: {samples: 1000000000, seed: 1, fields: {pipeline.voxel_leaf_m: {min: 0.1, max: 0.2}}}\n", "samples")
grid = "name: s\nexperiment: default\nseeds: 1000\ngrid:\n" + "".join(f"  pipeline.registration.{k}: [{', '.join(str(v) for v in range(1, 40))}]\n" for k in ["max_iterations", "normal_k", "gicp_covariance_k", "ndt_step_size_m"])
sweep("grid_huge.yaml", grid, "grid")
sweep("unknown_field.yaml", "name: s\nexperiment: default\nseeds: 1\ngrid: {pipeline.voxel_lief_m: [0.1]}\n", "voxel_lief_m")
sweep("experiment_missing.yaml", "name: s\nexperiment: nowhere.yaml\nseeds: 1\n", "nowhere.yaml")
sweep("seeds_zero.yaml", "name: s\nexperiment: default\nseeds: 0\n", "seeds")
sweep("seed_list_text.yaml", "name: s\nexperiment: default\nseeds: [1, two]\n", "seeds")

# Extrinsics, through `register --init` and `evaluate --extrinsics`.
INIT = "register --cloud top=good.pcd --cloud front=good.pcd --init {f} --out out"
def extr(name, text, expect):
    w(name, text); case("extr_" + name.replace(".", "_"), expect, INIT.format(f=name))
def ex(top="xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]"):
    return "base_frame: base_link\nsensors:\n  top: {" + top + "}\n  front: {xyz_m: [0.7, 0, 1], rpy_deg: [0, 5, 0]}\n"
extr("missing_sensor.yaml", "sensors:\n  top: {xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]}\n", "front")
extr("far.yaml", ex("xyz_m: [1.0e30, 0, 1.9], rpy_deg: [0, 0, 0]"), "xyz_m")
extr("not_map.yaml", "sensors: 3\n", "sensors")
extr("zero_quaternion.yaml", ex("xyz_m: [0, 0, 1.9], quaternion_xyzw: [0, 0, 0, 0]"), "quaternion_xyzw")
extr("nan.yaml", ex("xyz_m: [.nan, 0, 1.9], rpy_deg: [0, 0, 0]"), "xyz_m")
extr("short_xyz.yaml", ex("xyz_m: [0, 1.9], rpy_deg: [0, 0, 0]"), "xyz_m")
case("extr_evaluate_missing", "nowhere.yaml", "evaluate --cloud top=good.pcd --cloud front=good.pcd --extrinsics nowhere.yaml --out out")

# Photo experiments, through `photo`.
def photo(name, text, expect):
    w(name, text); case("photo_" + name.replace(".", "_"), expect, f"photo {name} --out out")
photo("photo_preset.yaml", "preset: drone\n", "preset")
photo("photo_source.yaml", "reference: {source: lidar}\n", "reference.source")
photo("photo_noise_on_rig.yaml", "reference: {source: rig, range_noise_m: 0.01}\n", "reference.range_noise_m")
photo("photo_stations.yaml", "reference: {source: rig, stations: [[1, 2, 0]]}\n", "reference.stations[0]")
photo("photo_far_station.yaml", "reference: {source: rig, stations: [[1.0e30, 2, 0, 0]]}\n", "reference.stations[0]")
photo("photo_extrinsics_missing.yaml", "reference: {source: rig, extrinsics: nowhere.yaml}\n", "nowhere.yaml")
photo("photo_extrinsics_one.yaml", "reference: {source: rig, extrinsics: missing_sensor.yaml}\n", "sensors.front")

# Options.
case("opt_threads_negative", "--threads", "run --threads -1 --out out")
case("opt_threads_huge", "--threads", "run --threads 100000 --out out")
case("opt_seed_negative", "--seed", "run --seed -5 --out out")
case("opt_seed_text", "--seed", "run --seed abc --out out")
case("opt_jobs_zero", "--jobs", "sweep shard.yaml --jobs 0 --out out")
case("opt_shard_bad", "--shard", "sweep shard.yaml --shard 3/2 --out out")
w("shard.yaml", "name: s\nexperiment: default\nseeds: 1\n")
case("opt_cloud_no_equals", "--cloud", "register --cloud good.pcd --cloud b=good.pcd --out out")
case("opt_cloud_twice", "--cloud", "register --cloud a=good.pcd --cloud a=good.pcd --out out")
case("opt_unknown", "--frobnicate", "run --frobnicate --out out")
w("afile", "x")
case("opt_out_is_file", "afile", "run --out afile/sub")
case("opt_unit_bad", "--unit", "scene info good.obj --unit parsec")
w("good.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
case("opt_base_frame_empty", "--base-frame", "register --cloud a=good.pcd --cloud b=good.pcd --base-frame '' --out out")

# The fuzzers' findings (tests/fuzz/regressions), each through the command that reads its kind.
REGRESSIONS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fuzz", "regressions")
for target in sorted(os.listdir(REGRESSIONS)) if os.path.isdir(REGRESSIONS) else []:
    if target == "fuzz_sweep":
        for name in sorted(os.listdir(os.path.join(REGRESSIONS, target))):
            with open(os.path.join(REGRESSIONS, target, name), "rb") as src:
                w("fuzz_" + name, src.read())
            case("sweep_fuzz_" + name.replace(".", "_"), "fuzz_" + name, f"sweep fuzz_{name} --out out")
        continue
    if not target.startswith(("fuzz_mesh_", "fuzz_cloud_")):
        continue
    for name in sorted(os.listdir(os.path.join(REGRESSIONS, target))):
        if name == "face_colour_of_complex_face.ply":
            continue  # a valid mesh with a face OpenMesh cannot add: it loads (the finding was a crash)
        with open(os.path.join(REGRESSIONS, target, name), "rb") as src:
            data = src.read()
        (mesh if target.startswith("fuzz_mesh_") else cloud)("fuzz_" + name, data, "fuzz_" + name)

with open(os.path.join(out, "cases.txt"), "w") as f:
    for n, e, a in cases: f.write(f"{n}\t{e}\t{a}\n")
print(len(cases), "cases")
