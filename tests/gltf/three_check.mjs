// Plays a glTF file in three.js (GLTFLoader, AnimationMixer) and compares what it shows at given times
// with Sketchform's OBJ export of the same frame.
//   node tests/gltf/three_check.mjs FILE.glb FRACTION TIME=FRAME.obj...
// At each TIME (seconds) the animation is set with AnimationMixer.setTime, morph targets are blended on
// the CPU as three.js's shaders do (base + sum of influence x target, targets relative), and every mesh
// whose world transform is not collapsed (visibility is a scale to zero) is matched by name with an
// object of the OBJ (names as the OBJ export writes them). The OBJ writes a mesh's welded vertices (a
// pole is one vertex) and glTF its corners (a pole's fan keeps one per UV, as the seam does), so the two
// are compared as point sets, both ways: every OBJ vertex must have a three.js vertex, and every
// three.js vertex an OBJ vertex, within FRACTION of the object's largest extent (plus float rounding).
// Prints the worst error per time; exit 1 on any mismatch, missing or extra object.
import { readFile } from 'node:fs/promises';
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const [file, fractionText, ...pairs] = process.argv.slice(2);
const fraction = Number(fractionText);

// The OBJ export's object names: whitespace, control characters and '#' become '_'.
const objName = (name) => name.replace(/[\x00-\x20\x7f#]/g, '_');

function parseObj(text) {
  const objects = [];
  let current = null;
  for (const line of text.split('\n')) {
    if (line.startsWith('o ')) {
      current = { name: line.slice(2).trim(), positions: [] };
      objects.push(current);
    } else if (line.startsWith('v ') && current) {
      const [, x, y, z] = line.trim().split(/\s+/);
      current.positions.push(new THREE.Vector3(Number(x), Number(y), Number(z)));
    }
  }
  return objects;
}

const bytes = await readFile(file);
const gltf = await new Promise((resolve, reject) =>
  new GLTFLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '', resolve, reject));
const mixer = new THREE.AnimationMixer(gltf.scene);
for (const clip of gltf.animations) {
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce);
  action.clampWhenFinished = true;
  action.play();
}

let failed = false;
for (const pair of pairs) {
  const at = pair.indexOf('=');
  const time = Number(pair.slice(0, at));
  const objects = parseObj(await readFile(pair.slice(at + 1), 'utf8'));
  mixer.setTime(time);
  gltf.scene.updateMatrixWorld(true);
  const shown = [];
  gltf.scene.traverse((o) => {
    if (!o.isMesh || o.matrixWorld.determinant() === 0) return;
    shown.push(o);
  });
  const unmatched = new Set(shown);
  let worst = 0;
  let worstName = '';
  for (const object of objects) {
    const mesh = [...unmatched].find((m) => objName(m.userData.component ?? m.name) === object.name);
    if (!mesh) {
      console.log(`t=${time}: ${object.name} is in the OBJ but three.js shows no such mesh`);
      failed = true;
      continue;
    }
    unmatched.delete(mesh);
    const geometry = mesh.geometry;
    const base = geometry.attributes.position;
    const targets = geometry.morphAttributes.position ?? [];
    const influences = mesh.morphTargetInfluences ?? [];
    if (targets.length > 0 && !geometry.morphTargetsRelative) throw new Error('glTF morph targets are relative');
    const box = new THREE.Box3().setFromPoints(object.positions);
    const size = box.getSize(new THREE.Vector3());
    const extent = Math.max(size.x, size.y, size.z);
    const tolerance = fraction * extent + 1e-5 * Math.max(extent, 1);
    const shownPoints = [];
    for (let k = 0; k < base.count; ++k) {
      const p = new THREE.Vector3().fromBufferAttribute(base, k);
      for (let t = 0; t < targets.length; ++t) {
        if (influences[t]) {
          p.x += influences[t] * targets[t].getX(k);
          p.y += influences[t] * targets[t].getY(k);
          p.z += influences[t] * targets[t].getZ(k);
        }
      }
      shownPoints.push(p.applyMatrix4(mesh.matrixWorld));
    }
    // The largest distance from a point of `from` to the nearest of `to`, over a grid of cells one
    // tolerance wide: a point with nothing in its 27 cells is farther than the tolerance, and only then
    // is its nearest found by a full search, for the message.
    const farthest = (from, to) => {
      const cell = (v) => [Math.floor(v.x / tolerance), Math.floor(v.y / tolerance), Math.floor(v.z / tolerance)];
      const grid = new Map();
      for (const q of to) {
        const key = cell(q).join(',');
        if (!grid.has(key)) grid.set(key, []);
        grid.get(key).push(q);
      }
      let worstDistance = 0;
      for (const q of from) {
        const [cx, cy, cz] = cell(q);
        let nearest = Infinity;
        for (let dx = -1; dx <= 1; ++dx)
          for (let dy = -1; dy <= 1; ++dy)
            for (let dz = -1; dz <= 1; ++dz)
              for (const r of grid.get(`${cx + dx},${cy + dy},${cz + dz}`) ?? []) nearest = Math.min(nearest, q.distanceTo(r));
        if (nearest > tolerance) for (const r of to) nearest = Math.min(nearest, q.distanceTo(r));
        worstDistance = Math.max(worstDistance, nearest);
      }
      return worstDistance;
    };
    const error = Math.max(farthest(object.positions, shownPoints), farthest(shownPoints, object.positions));
    if (error > tolerance) {
      console.log(`t=${time}: ${object.name}: off by ${error} (tolerance ${tolerance})`);
      failed = true;
    }
    if (error / tolerance > worst) {
      worst = error / tolerance;
      worstName = object.name;
    }
  }
  for (const mesh of unmatched) {
    console.log(`t=${time}: three.js shows ${mesh.name}, which the OBJ does not have`);
    failed = true;
  }
  console.log(`t=${time}: ${objects.length} objects, worst ${worstName} at ${(100 * worst).toFixed(1)}% of its tolerance`);
}
process.exit(failed ? 1 : 0);
