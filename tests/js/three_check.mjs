// SPDX-License-Identifier: MIT
// node three_check.mjs FILE.glb DURATION NODES [SCREENSHOT.png] [--reference REF.json]
//                      [--clip NAME]
// Loads FILE with three.js's GLTFLoader in headless Chromium (Debian's
// /usr/bin/chromium, driven by playwright-core), checks that the animation
// lasts DURATION seconds (to 1 ms) and that the scene has NODES named nodes
// of the hand, plays the animation to each letter's hold (from the asset's
// extras), renders it and, with SCREENSHOT, saves the page as a PNG with
// the hand at the second letter's hold. With --reference (the output of
// tests/support/gltf_reference_helper.cpp) the asset must hold a
// SkinnedMesh, and at each of the reference's times the played animation
// must put the fingertip (the joint node's world matrix applied to
// (0, length, 0)) and the skinned vertex (three.js's own skinning) within
// 1 mm of our FK's. With --clip (an asset of `dactyl export --alphabet`) the
// clip named NAME is the one played and checked, a clip "NAME release" must
// be there too, the hand must move over the clip, and the picture shows
// its hold. Exits with 1 on any mismatch.
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const argv = process.argv.slice(2);
const refAt = argv.indexOf('--reference');
const referenceFile = refAt >= 0 ? argv[refAt + 1] : undefined;
if (refAt >= 0) argv.splice(refAt, 2);
const clipAt = argv.indexOf('--clip');
const clipName = clipAt >= 0 ? argv[clipAt + 1] : '';
if (clipAt >= 0) argv.splice(clipAt, 2);
const [file, wantDuration, wantNodes, screenshot] = argv;
if (!file || !wantDuration || !wantNodes || (refAt >= 0 && !referenceFile) ||
    (clipAt >= 0 && !clipName)) {
  console.error('usage: node three_check.mjs FILE.glb DURATION NODES [SCREENSHOT.png] ' +
                '[--reference REF.json] [--clip NAME]');
  process.exit(2);
}
const here = path.dirname(fileURLToPath(import.meta.url));
const three = path.join(here, 'node_modules', 'three');

const page = `<!doctype html><html><head><meta charset="utf-8">
<style>body{margin:0;background:#dfe3ea;font:14px sans-serif}#label{position:absolute;left:12px;top:8px}</style>
<script type="importmap">{"imports":{"three":"/three/build/three.module.js","three/addons/":"/three/examples/jsm/"}}</script>
</head><body><div id="label"></div><script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
const clipName = ${JSON.stringify(clipName)};
try {
  const gltf = await new GLTFLoader().loadAsync('/asset.glb');
  // The clip asked for by name (GLTFLoader names clips as the asset does),
  // or the only one.
  const clip = clipName ? THREE.AnimationClip.findByName(gltf.animations, clipName)
                        : gltf.animations[0];
  if (!clip) throw new Error('no clip named ' + JSON.stringify(clipName));
  const clipJson = gltf.parser.json.animations.find((a) => a.name === clip.name);
  const releaseFound = !!THREE.AnimationClip.findByName(gltf.animations, clipName + ' release');
  const names = new Set();
  gltf.scene.traverse((o) => { if (o.name) names.add(o.name); });
  const meshes = [];
  gltf.scene.traverse((o) => { if (o.isMesh) meshes.push(o); });
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setSize(480, 480);
  document.body.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfe3ea);
  scene.add(gltf.scene);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.set(0.4, 0.8, 1);
  scene.add(sun);
  const mixer = new THREE.AnimationMixer(gltf.scene);
  mixer.clipAction(clip).play();
  // Against our FK: the fingertip by the joint's node, the vertex by
  // three.js's skinning of the SkinnedMesh.
  const skinned = meshes.filter((m) => m.isSkinnedMesh);
  const reference = await fetch('/reference.json').then((r) => (r.ok ? r.json() : null));
  const compared = [];
  if (reference) {
    const bone = gltf.scene.getObjectByName(reference.joint);
    for (const s of reference.samples) {
      mixer.setTime(s.time);
      gltf.scene.updateMatrixWorld(true);
      const tip = new THREE.Vector3(0, reference.length, 0).applyMatrix4(bone.matrixWorld);
      const row = { time: s.time, tip: tip.distanceTo(new THREE.Vector3(...s.fingertip)) };
      if (skinned.length === 1) {
        const v = skinned[0].getVertexPosition(reference.vertex, new THREE.Vector3());
        v.applyMatrix4(skinned[0].matrixWorld);
        row.vertex = v.distanceTo(new THREE.Vector3(...s.vertex));
      }
      compared.push(row);
    }
  }
  // Over the clip the hand moves: the fingertip's joint at the start and
  // at seven times within (a looping action at its duration is at 0 again).
  const moving = gltf.scene.getObjectByName('index_3');
  const at = (time) => {
    mixer.setTime(time);
    gltf.scene.updateMatrixWorld(true);
    return moving.getWorldPosition(new THREE.Vector3());
  };
  const start = at(0);
  let moved = 0;
  for (let k = 1; k < 8; ++k) moved = Math.max(moved, start.distanceTo(at((k / 8) * clip.duration)));
  // A text's clip lists its letters; a letter's clip is its letter, its
  // times counted from clip_start.
  const extras = clipJson.extras || {};
  const letters = extras.letters ||
    (extras.letter ? [{ text: extras.letter, hold_start: extras.hold_start - extras.clip_start,
                        hold_end: extras.hold_end - extras.clip_start }] : []);
  const hold = letters.length > 1 ? letters[1] : letters[0];
  const t = hold ? (hold.hold_start + hold.hold_end) / 2 : 0;
  mixer.setTime(t);
  // Framed on the hand: a little above the palm, from in front.
  gltf.scene.updateMatrixWorld(true);
  const palm = gltf.scene.getObjectByName('palm');
  const target = palm ? palm.getWorldPosition(new THREE.Vector3()) : new THREE.Vector3();
  target.y += 0.06;
  const camera = new THREE.PerspectiveCamera(30, 1, 0.01, 10);
  camera.position.set(target.x, target.y, target.z + 0.55);
  camera.lookAt(target);
  renderer.render(scene, camera);
  // The hand covers part of the picture: count pixels unlike the background.
  const gl = renderer.getContext();
  const px = new Uint8Array(480 * 480 * 4);
  gl.readPixels(0, 0, 480, 480, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let covered = 0;
  for (let i = 0; i < px.length; i += 4) {
    if (Math.abs(px[i] - 0xdf) + Math.abs(px[i + 1] - 0xe3) + Math.abs(px[i + 2] - 0xea) > 30) covered++;
  }
  document.getElementById('label').textContent =
    'three.js ' + THREE.REVISION + ': "' + (hold ? hold.text : '') + '" at ' + t.toFixed(2) + ' s';
  window.result = { duration: clip.duration, tracks: clip.tracks.length, names: [...names],
                    clip: clip.name, clips: gltf.animations.length, releaseFound, moved,
                    meshes: meshes.length, skinned: skinned.length, compared,
                    letters: letters.length, covered: covered / (480 * 480),
                    revision: THREE.REVISION };
} catch (e) {
  window.result = { error: String(e && e.stack || e) };
}
</script></body></html>`;

const types = { '.js': 'text/javascript', '.html': 'text/html', '.glb': 'model/gltf-binary' };
const server = createServer(async (req, res) => {
  try {
    const url = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    let body, type;
    if (url === '/') { body = page; type = types['.html']; }
    else if (url === '/asset.glb') { body = await readFile(file); type = types['.glb']; }
    else if (url === '/reference.json' && referenceFile) {
      body = await readFile(referenceFile); type = 'application/json';
    }
    else if (url.startsWith('/three/')) {
      const p = path.join(three, path.normalize(url.slice('/three/'.length)));
      if (!p.startsWith(three)) throw new Error('outside');
      body = await readFile(p); type = types[path.extname(p)] || 'application/octet-stream';
    } else { throw new Error('not found'); }
    res.writeHead(200, { 'Content-Type': type });
    res.end(body);
  } catch {
    res.writeHead(404);
    res.end();
  }
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const port = server.address().port;
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
let failed = false;
try {
  const tab = await browser.newPage({ viewport: { width: 480, height: 480 } });
  tab.on('pageerror', (e) => console.error('page error:', e.message));
  await tab.goto(`http://127.0.0.1:${port}/`);
  await tab.waitForFunction(() => window.result !== undefined, null, { timeout: 30000 });
  const r = await tab.evaluate(() => window.result);
  if (r.error) throw new Error(r.error);
  const hand = r.names.filter((n) => /^(forearm|palm|thumb_\d|index_\d|middle_\d|ring_\d|pinky_\d)$/.test(n));
  console.log(`three.js r${r.revision}: clip "${r.clip}" of ${r.clips}, ` +
              `duration ${r.duration.toFixed(3)} s, ${r.tracks} tracks, ` +
              `${hand.length} hand nodes, ${r.meshes} meshes (${r.skinned} skinned), ` +
              `${r.letters} letters, ` +
              `hand covers ${(100 * r.covered).toFixed(1)} % of the picture`);
  if (Math.abs(r.duration - Number(wantDuration)) > 1e-3) {
    console.log(`FAIL: duration ${r.duration}, expected ${wantDuration}`); failed = true;
  }
  if (hand.length !== Number(wantNodes)) {
    console.log(`FAIL: ${hand.length} hand nodes, expected ${wantNodes}`); failed = true;
  }
  if (!(r.covered > 0.02)) { console.log('FAIL: the rendered hand is missing'); failed = true; }
  if (clipName) {
    console.log(`index_3 moves up to ${(1000 * r.moved).toFixed(1)} mm from where the clip starts`);
    if (!r.releaseFound) { console.log(`FAIL: no clip "${clipName} release"`); failed = true; }
    if (!(r.moved > 1e-3)) { console.log('FAIL: the hand does not move over the clip'); failed = true; }
  }
  if (referenceFile) {
    if (r.skinned !== 1) { console.log(`FAIL: ${r.skinned} skinned meshes, expected 1`); failed = true; }
    if (r.compared.length !== 3) { console.log('FAIL: the reference has no three times'); failed = true; }
    for (const c of r.compared) {
      console.log(`at ${c.time.toFixed(3)} s: fingertip ${(1000 * c.tip).toFixed(3)} mm, ` +
                  `skinned vertex ${c.vertex === undefined ? '-' : (1000 * c.vertex).toFixed(3)} mm ` +
                  'from our FK');
      if (!(c.tip <= 1e-3) || !(c.vertex <= 1e-3)) {
        console.log(`FAIL: at ${c.time} s the hand is more than 1 mm from our FK`); failed = true;
      }
    }
  }
  if (screenshot) await tab.screenshot({ path: screenshot });
} catch (e) {
  console.log('FAIL: ' + e.message);
  failed = true;
} finally {
  await browser.close();
  server.close();
}
process.exit(failed ? 1 : 0);
