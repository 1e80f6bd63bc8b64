#!/usr/bin/env bash
# komorebi-render's contract: exit codes, messages that name the problem, the outputs it
# promises, and no validation message in any run. Usage: cli_test.sh BIN_DIR SOURCE_DIR
set -u
bin="$1/komorebi-render"
src="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export KOMOREBI_VALIDATION=sync XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}"
failures=0 passed=0

# expect CODE PATTERN ARGS...: exit code CODE and stderr+stdout matching PATTERN.
expect() {
  local code="$1" pattern="$2"
  shift 2
  local out rc
  out=$("$bin" "$@" 2>&1)
  rc=$?
  if [ "$rc" -ne "$code" ] || ! grep -qiE -- "$pattern" <<<"$out" || grep -q "\[vulkan" <<<"$out"; then
    echo "FAIL: komorebi-render $* -> exit $rc (want $code), output:"
    echo "$out" | head -5
    failures=$((failures + 1))
  else
    passed=$((passed + 1))
  fi
}

# Bad arguments: exit 2 and a message naming the option.
expect 2 "convert.*sun-elevation" --sun-elevation abc
expect 2 "sun-elevation.*\[-90, 90\]" --sun-elevation 95
expect 2 "sun-elevation.*finite" --sun-elevation nan
expect 2 "sun-azimuth.*finite" --sun-azimuth inf
expect 2 "radius" --sun-radius 0
expect 2 "radius" --sun-radius 11
expect 2 "limb" --limb-darkening 2
expect 2 "size" --size 0
expect 2 "size" --size 10x
expect 2 "ground-rect.*4" --ground-rect 1,2,3
expect 2 "ground-rect.*X0 < X1" --ground-rect 1,0,0,1
expect 2 "ground-rect.*'x'" --ground-rect 0,0,x,1
expect 2 "method.*auto" --method fastest
expect 2 "eclipse" --eclipse 0.1
expect 2 "frames" --frames 0
expect 2 "separable-rank.*\[0, 8\]" --separable-rank 9
expect 2 "layers.*\[1, 8\]" --layers 0
expect 2 "bogus" --bogus
expect 2 "excl" --eclipse 0.1,0 --sun-image "$src/tests/data/sun_F.png"
# Bad files: exit 2 and a message naming the file.
expect 2 "nonexistent.glb" --scene "$work/nonexistent.glb"
expect 2 "scene_invalid_json" --scene "$src/tests/data/scene_invalid_json.gltf"
expect 2 "scene_no_meshes" --scene "$src/tests/data/scene_no_meshes.gltf"
expect 2 "nonexistent.png" --sun-image "$work/nonexistent.png"
expect 2 "cannot write" --visibility-out "$work/no/such/dir/v.exr" --size 16
expect 2 "view-visibility-out: cannot write" --view-visibility-out "$work/no/such/dir/v.exr" --size 16
expect 2 "image-out: cannot write" --image-out "$work/no/such/dir/v.png" --size 16
# The view: a camera whose eye is its target, a field of view outside (0, 180), values that
# are not finite, an empty view, a bad ground-plane mode or cascade count.
expect 2 "camera.*target must differ" --camera 1,2,3,1,2,3
expect 2 "camera.*field of view" --camera 0,1,0,0,0,-1,180
expect 2 "camera.*field of view" --camera 0,1,0,0,0,-1,0
expect 2 "camera.*finite" --camera 0,1,nan,0,0,-1
expect 2 "camera.*6 or 7" --camera 0,1,0
expect 2 "view-size" --view-size 0x0
expect 2 "ground-plane.*on or off" --ground-plane maybe
expect 2 "cascades.*\[1, 4\]" --cascades 5
expect 2 "far-field.*>= 0 metres" --far-field -1
expect 2 "far-field" --far-field nan
expect 2 "level-cache: 'maybe' is not on or off" --level-cache maybe
expect 2 "built-in scene 'jungle'.*garden" --scene builtin:jungle
# Devices.
expect 0 "llvmpipe" --list-devices
expect 2 "no Vulkan device matches .no-such-gpu" --device no-such-gpu
expect 2 "\[0\] llvmpipe" --device no-such-gpu
out=$(VK_DRIVER_FILES=/nonexistent.json VK_ICD_FILENAMES=/nonexistent.json "$bin" --size 16 2>&1); rc=$?
if [ "$rc" -ne 1 ] || ! grep -qiE "driver|device" <<<"$out"; then
  echo "FAIL: no driver -> exit $rc: $out"; failures=$((failures + 1)); else passed=$((passed + 1)); fi

# More bad files (README "Bad input"), written here so no broken file is committed twice.
printf 'glTF\x02\x00\x00\x00\x00\x10\x00\x00\x10\x00\x00\x00JSON{"asset"' >"$work/truncated.glb"
expect 2 "truncated.glb: invalid GLB" --scene "$work/truncated.glb"
expect 2 "scene_bad_accessor.gltf: mesh 0 primitive 0 POSITION: accessor 7 out of range" \
  --scene "$src/tests/data/scene_bad_accessor.gltf"
expect 2 "scene_missing_texture.gltf: material 0 baseColorTexture.*file not found" \
  --scene "$src/tests/data/scene_missing_texture.gltf"
mkdir -p "$work/undecodable"
cp "$src/tests/data/scene_missing_texture.gltf" "$work/undecodable/"
echo "not a PNG" >"$work/undecodable/scene_does_not_exist.png"
expect 2 "image 0 .* cannot be decoded" --scene "$work/undecodable/scene_missing_texture.gltf"
echo "solid cube" >"$work/cube.obj"
expect 2 "cube.obj: invalid glTF" --scene "$work/cube.obj"
: >"$work/empty.png"
expect 2 "empty.png.*cannot be read" --sun-image "$work/empty.png"
printf 'P5\n3 2\n255\n\x01\x02\x03\x04\x05\x06' >"$work/wide.pgm"
expect 2 "wide.pgm.*must be square.*3x2" --sun-image "$work/wide.pgm"
printf 'P5\n2 2\n255\n\x00\x00\x00\x00' >"$work/black.pgm"
expect 2 "black.pgm.*all black" --sun-image "$work/black.pgm"
{ printf 'Pf\n2 2\n-1.0\n'; printf '\x00\x00\xc0\x7f\x00\x00\x80\x3f\x00\x00\x80\x3f\x00\x00\x80\x3f'; } >"$work/nan.pfm"
expect 2 "nan.pfm.*finite" --sun-image "$work/nan.pfm"
# A 23 kB PNG whose header claims 40000 x 40000 pixels (18 GB as float): refused from the header.
python3 - "$work/huge.png" <<'PY'
import struct, sys, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
rows = zlib.compress(b'\0' * (1 + 3 * 40000) * 100)
open(sys.argv[1], 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 40000, 40000, 8, 2, 0, 0, 0))
                              + chunk(b'IDAT', rows) + chunk(b'IEND', b''))
PY
expect 2 "huge.png.*40000x40000; sun images up to 4096x4096" --sun-image "$work/huge.png"
# A 40-byte OpenEXR file whose header attribute claims 1.9 GB (OpenEXR would allocate it).
{ printf 'v/1\x01\x02\x00\x00\x00capDate\x00string\x00'; printf '\x13\x00\x00\x72'; printf 'oiio'; } >"$work/bad.exr"
expect 2 "bad.exr.*OpenEXR attribute 'capDate' claims 1912602643 bytes" --sun-image "$work/bad.exr"
# An attribute name past OpenEXR's 31 characters: OpenEXR would read its tail as the type and size.
{ printf 'v/1\x01\x02\x00\x00\x00'; printf 'a%.0s' $(seq 40); printf '\x00string\x00\x04\x00\x00\x00oiio\x00'; } >"$work/long.exr"
expect 2 "long.exr.*OpenEXR header name of 40 characters; at most 31" --sun-image "$work/long.exr"
# An int attribute declaring 8 bytes: OpenEXR reads 4 and parses the rest as the next name.
{ printf 'v/1\x01\x02\x00\x00\x00x\x00int\x00\x08\x00\x00\x00'; printf '\x01\x00\x00\x00\x02\x00\x00\x00\x00'; } >"$work/int8.exr"
expect 2 "int8.exr.*OpenEXR attribute 'x' of type 'int' declares 8 bytes, but its value takes 4" --sun-image "$work/int8.exr"
# A preview of 2^31 x 2^31 pixels declaring 8 bytes (w * h * 4 wraps to 0 in 64 bits).
{ printf 'v/1\x01\x02\x00\x00\x00p\x00preview\x00\x08\x00\x00\x00'; printf '\x00\x00\x00\x80\x00\x00\x00\x80\x00'; } >"$work/preview.exr"
expect 2 "preview.exr.*attribute 'p' of type 'preview' declares 8 bytes, but its value takes more than the file holds" --sun-image "$work/preview.exr"
# A 2x2 PNG whose tEXt chunk claims 2 GB (libpng would allocate and touch it).
python3 - "$work/text.png" <<'PY'
import struct, sys, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
open(sys.argv[1], 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 2, 2, 8, 0, 0, 0, 0))
                              + struct.pack('>I', 0x7fffffff) + b'tEXtComment\0')
PY
expect 2 "text.png.*PNG chunk 'tEXt' claims 2147483647 bytes" --sun-image "$work/text.png"
expect 2 "sun-map-size.*16384" --sun-map-size 99999
expect 2 "no Vulkan device matches '7'" --device 7
out=$(VK_DRIVER_FILES=/nonexistent.json VK_ICD_FILENAMES=/nonexistent.json "$bin" --list-devices 2>&1); rc=$?
if [ "$rc" -ne 1 ] || ! grep -q "no Vulkan driver is installed" <<<"$out"; then
  echo "FAIL: --list-devices without a driver -> exit $rc: $out"; failures=$((failures + 1)); else passed=$((passed + 1)); fi

# Negative values as option values, both spellings, and every output file.
expect 0 "wrote" --ground-rect -2,-5,0,-3 --size 32x24 --visibility-out "$work/a.exr"
expect 0 "wrote" --ground-rect=-2,-5,0,-3 --size 32 --visibility-out "$work/b.exr" --image-out "$work/b.png" \
  --view-size 64x36 --profile-out "$work/b.json" --graph-out "$work/b.dot" --trace-out "$work/b.trace.json" --frames 2
# Every registered method runs (the names come from the registry, as --method reads them);
# auto names what it resolved to: layered over the maple's dense crown, sat or brute elsewhere.
methods=$("$bin" --list-methods | sed -n 's/^| `\([a-z]*\)` | .*/\1/p')
[ -n "$methods" ] || { echo "FAIL: --list-methods printed no method"; failures=$((failures + 1)); }
for m in $methods auto; do
  expect 0 "method $m|method sat|method brute|method layered \(casters" --method $m --ground-rect -4.5,-7,-1.5,-4 --size 32 --visibility-out "$work/$m.exr"
done
# The README's method table is the registry's, line for line.
readme_table=$(sed -n '/<!-- methods:begin/,/<!-- methods:end -->/p' "$src/README.md" | sed '1d;$d')
if [ "$readme_table" != "$("$bin" --list-methods)" ]; then
  echo "FAIL: README.md's method table differs from komorebi-render --list-methods:"
  diff <(echo "$readme_table") <("$bin" --list-methods) | head -20
  failures=$((failures + 1))
else
  passed=$((passed + 1))
fi
expect 0 "rank 2" --method separable --separable-rank 2 --ground-rect -1,-1,1,1 --size 16 --visibility-out "$work/s2.exr"
expect 0 "warning: eclipse: the moon hides the whole sun" --eclipse 0,0 --ground-rect -1,-1,1,1 --size 8 \
  --visibility-out "$work/eclipse.exr"
expect 0 "skipped" --sun-elevation -5 --ground-rect -1,-1,1,1 --size 8 --visibility-out "$work/night.exr"
for f in a.exr b.exr b.png b.json b.dot b.trace.json night.exr eclipse.exr; do
  [ -s "$work/$f" ] || { echo "FAIL: $f was not written"; failures=$((failures + 1)); }
done
if command -v oiiotool >/dev/null; then
  dims=$(oiiotool --info "$work/a.exr" | grep -oE "[0-9]+ x +[0-9]+" | head -1 | tr -d ' ')
  [ "$dims" = "32x24" ] || { echo "FAIL: a.exr is $dims, want 32x24"; failures=$((failures + 1)); }
  for m in night eclipse; do
    max=$(oiiotool "$work/$m.exr" --printstats | awk '/Stats Max/ {print $3}')
    [ "$max" = "0.000000" ] || { echo "FAIL: the $m map is not all 0 (max $max)"; failures=$((failures + 1)); }
  done
fi
python3 - "$work/b.json" <<'PY' || failures=$((failures + 1))
import json, sys
p = json.load(open(sys.argv[1]))
for key in ("device", "frames", "method", "passes", "total_gpu_ms_median"):
    assert key in p, key
assert p["frames"] == 2, p["frames"]
for name in ("sun", "kernel", "ground_map", "lighting"):
    assert name in p["passes"], name
    assert p["passes"][name]["gpu_ms_median"] > 0, name
    assert "gpu_ms_min" in p["passes"][name], name
PY
grep -q "digraph" "$work/b.dot" || { echo "FAIL: b.dot is not DOT"; failures=$((failures + 1)); }

# komorebi-bench's subset options name what matches nothing (exit 2, before any device work).
bench_bin="$1/komorebi-bench"
if [ -x "$bench_bin" ]; then
  bin="$bench_bin"
  expect 2 "--methods: no method variant is called 'fast'" --methods sat,fast --out "$work/bench"
  expect 2 "--settings: 'r999' is in no key" --only radius --settings r999 --out "$work/bench"
  expect 2 "level-cache: 'yes' is not on or off" --level-cache yes --out "$work/bench"
  expect 2 "only.*views" --only views --out "$work/bench"
fi
walk_bin="$1/komorebi-walkthrough"
if [ -x "$walk_bin" ]; then
  bin="$walk_bin"
  expect 2 "level-cache: '1' is not on or off" --headless --level-cache 1
fi

# A forest as files ship it: 20 000 nodes placing one 20 000-vertex mesh load as one mesh and
# 20 000 instances (never flattened: that was ~19 GB) under a 2 GiB address-space limit, and a
# small ground map under them draws only the instances its light volume touches.
# The same placements through 20 000 distinct meshes that share one accessor cannot be
# instanced: flattening them runs out of memory and stops with a message naming the mesh,
# the node and what the copies already hold (exit 1), never a bare std::bad_alloc.
python3 - "$work/instanced.gltf" "$work/distinct.gltf" <<'PY'
import base64, json, struct, sys
n = 141  # grid vertices a side
pos = b"".join(struct.pack("<3f", i * 0.01, 1.0, j * 0.01) for j in range(n) for i in range(n))
idx = b"".join(struct.pack("<6I", a, a + 1, a + n, a + 1, a + n + 1, a + n)
               for a in (j * n + i for j in range(n - 1) for i in range(n - 1)))
data = pos + idx
for path, meshes in ((sys.argv[1], 1), (sys.argv[2], 20000)):
    gltf = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx)}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": n * n, "type": "VEC3",
                       "min": [0, 1, 0], "max": [(n - 1) * 0.01, 1, (n - 1) * 0.01]},
                      {"bufferView": 1, "componentType": 5125, "count": len(idx) // 4, "type": "SCALAR"}],
        "meshes": [{"name": "grid", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}] * meshes,
        "nodes": [{"mesh": k % meshes, "translation": [2.0 * (k % 141), 0, 2.0 * (k // 141)]} for k in range(20000)],
        "scenes": [{"nodes": list(range(20000))}],
        "scene": 0,
    }
    json.dump(gltf, open(path, "w"))
PY
out=$(prlimit --as=2147483648 "$1/komorebi-render" --scene "$work/instanced.gltf" --sun-elevation 90 \
  --ground-rect 0.2,0.2,1.2,1.2 --size 32 --visibility-out "$work/instanced.exr" 2>&1)
rc=$?
if [ "$rc" -ne 0 ] || ! grep -q "wrote $work/instanced.exr" <<<"$out"; then
  echo "FAIL: 20 000 instances under a 2 GiB limit -> exit $rc (want 0), output:"
  echo "$out" | tail -3
  failures=$((failures + 1))
else
  passed=$((passed + 1))
fi
out=$(prlimit --as=2147483648 "$1/komorebi-render" --scene "$work/distinct.gltf" 2>&1)
rc=$?
if [ "$rc" -ne 1 ] || ! grep -qE "out of host memory copying mesh 'grid' \(19881 vertices\).*node [0-9]+.*MiB" <<<"$out" ||
  grep -q "bad_alloc" <<<"$out"; then
  echo "FAIL: 20 000 distinct meshes under a 2 GiB limit -> exit $rc (want 1), output:"
  echo "$out" | head -3
  failures=$((failures + 1))
else
  passed=$((passed + 1))
fi

# A coarse ground map beside the view does not coarsen the view: its finest level keeps 1 cm.
alone=$("$1/komorebi-render" --view-size 320x180 --image-out "$work/view_alone.png" 2>&1 | grep "view level 0")
both=$("$1/komorebi-render" --view-size 320x180 --image-out "$work/view_both.png" --size 64 \
  --visibility-out "$work/ground_64.exr" 2>&1 | grep "view level 0")
if [ -z "$alone" ] || [ "$alone" != "$both" ] || ! cmp -s "$work/view_alone.png" "$work/view_both.png"; then
  echo "FAIL: a 64-pixel ground map beside the view changed the view: '$alone' / '$both'"
  failures=$((failures + 1))
else
  passed=$((passed + 1))
fi

echo "$passed passed, $failures failed"
[ "$failures" -eq 0 ]
