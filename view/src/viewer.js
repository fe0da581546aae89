// impnav's 3-D view of one run (view.html, docs/report.md "The 3-D view").
//
// Bundled with three.js into dist/viewer.js (`npm run build`), which impnav inlines into every
// run's view.html next to the run's data: a <script type="application/json" id="impnav-run">
// in the format written by src/report/view.cpp (format 1):
//
//   dim          2 (planar2: every point is x, y; drawn in the plane z = 0) or 3
//   frames       number of frames F; t[F] the time of each [s]
//   points       number of chain points P per frame (base, joints, tool point)
//   arm[F*P*dim] the chain points of every frame [m]
//   target[F*dim], clearance[F] (null: no obstacle), mode[F] (index into modes[])
//   pairs[F]     closest-point pairs acting in that frame: [ax, ay(, az), bx, by(, bz), ...]
//   obstacles    [{type: sphere|box|capsule|cylinder|plane, ...parameters, velocity?}]
//   tool_quat[F*4], target_quat[F*4]  optional: orientations [w, x, y, z] (poses)
//   links        optional (arms from files): the collision shapes, each in its body's frame:
//                {type: sphere|capsule|cylinder|box, body (-1: the base), link, ...parameters}
//   link_bodies[B], body_pose[F*B*7]  with links: the bodies that carry shapes and each one's
//                pose per frame, [x, y, z, qw, qx, qy, qz] (base frame)
//   closest_links, closest_link[F]  optional: the link closest to an obstacle per frame (index
//                into closest_links, -1: none)
//   start, range (repulsion range R or null), name, description, robot, status, error,
//   reached, time_to_reach, min_clearance, final_error
//
// The page plays the run; `#t=SECONDS` in the address shows that instant, paused. For tests,
// window.impnavView tells what is shown (ready, time, duration, frames, links: the link shapes
// drawn of an arm from a file, pairs: the closest-point pairs drawn at that instant) and
// document.body gets data-ready="1" once the first picture is drawn.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

import { COLOURS, buildObstacle, linkMesh, linkReach, v3 } from './shapes.js';

const CSS = `
html, body { margin: 0; height: 100%; overflow: hidden; font: 13px/1.35 system-ui, sans-serif;
  color: #1c1e21; background: #f4f5f7; }
#view { position: absolute; inset: 0; }
#info { position: absolute; left: 10px; top: 10px; max-width: 40ch; padding: 8px 10px;
  background: rgba(255,255,255,0.88); border-radius: 6px; box-shadow: 0 1px 3px rgba(0,0,0,.15); }
#info h1 { font-size: 15px; margin: 0 0 4px; }
#info p { margin: 2px 0; }
#info details p { max-height: 40vh; overflow: auto; }
#info summary { cursor: pointer; color: #555; }
#info .bad { color: #b00020; }
#legend span { display: inline-block; margin-right: 10px; white-space: nowrap; }
#legend i { display: inline-block; width: 10px; height: 10px; border-radius: 50%;
  margin-right: 4px; vertical-align: -1px; }
#bar { position: absolute; left: 10px; right: 10px; bottom: 10px; display: flex; gap: 10px;
  align-items: center; padding: 6px 10px; background: rgba(255,255,255,0.9); border-radius: 6px;
  box-shadow: 0 1px 3px rgba(0,0,0,.15); }
#bar input[type=range] { flex: 1; }
#bar button { min-width: 5.5em; }
#clock { font-variant-numeric: tabular-nums; white-space: nowrap; }
#state { font-variant-numeric: tabular-nums; white-space: nowrap; color: #555; }
`;

function el(tag, attrs = {}, text = '') {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

function fmt(x, digits = 3) {
  return x === null || x === undefined ? '–' : Number(x).toFixed(digits);
}

// ---------------------------------------------------------------------------------------------

class RunData {
  constructor(d) {
    if (d.format !== 1) throw new Error(`view data: format ${d.format}, this page reads format 1`);
    this.d = d;
    this.dim = d.dim;
    this.frames = d.frames;
    this.points = d.points;
    this.t = d.t;
    if (this.t.length !== this.frames || d.arm.length !== this.frames * this.points * this.dim ||
        d.target.length !== this.frames * this.dim)
      throw new Error('view data: array lengths do not match frames/points');
    this.t0 = this.t[0];
    this.t1 = this.t[this.frames - 1];
    this.bodies = d.links ? d.link_bodies.length : 0;
    if (d.links && d.body_pose.length !== this.frames * this.bodies * 7)
      throw new Error('view data: body_pose does not have 7 numbers per body and frame');
  }
  vec(arr, k) {  // the k-th point of a dim-packed array as a 3-vector
    const o = k * this.dim;
    return new THREE.Vector3(arr[o], arr[o + 1], this.dim === 3 ? arr[o + 2] : 0);
  }
  // Frame index i and weight w with t between t[i] and t[i+1].
  locate(t) {
    const ts = this.t;
    if (t <= ts[0]) return [0, 0];
    if (t >= ts[ts.length - 1]) return [ts.length - 1, 0];
    let lo = 0, hi = ts.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (ts[mid] <= t) lo = mid; else hi = mid;
    }
    return [lo, (t - ts[lo]) / (ts[hi] - ts[lo])];
  }
  lerp(arr, stride, i, w, k) {
    const a = this.vec(arr, i * stride + k);
    if (w === 0 || i + 1 >= this.frames) return a;
    return a.lerp(this.vec(arr, (i + 1) * stride + k), w);
  }
  armPoint(i, w, k) { return this.lerp(this.d.arm, this.points, i, w, k); }
  target(i, w) { return this.lerp(this.d.target, 1, i, w, 0); }
  tool(i) { return this.vec(this.d.arm, i * this.points + this.points - 1); }
  // Body k's pose (k-th of link_bodies) between frames i and i+1: position lerped, rotation
  // slerped.
  bodyPose(i, w, k, position, quaternion) {
    const a = this.d.body_pose;
    const at = (f) => (f * this.bodies + k) * 7;
    const o = at(i);
    position.set(a[o], a[o + 1], a[o + 2]);
    quaternion.set(a[o + 4], a[o + 5], a[o + 6], a[o + 3]);
    if (w === 0 || i + 1 >= this.frames) return;
    const p = at(i + 1);
    position.lerp(new THREE.Vector3(a[p], a[p + 1], a[p + 2]), w);
    quaternion.slerp(new THREE.Quaternion(a[p + 4], a[p + 5], a[p + 6], a[p + 3]), w);
  }
  // Orientation [w, x, y, z] per frame (poses: tool_quat, target_quat), slerped; null if none.
  quat(name, i, w) {
    const a = this.d[name];
    if (!a) return null;
    const q = (k) => new THREE.Quaternion(a[4 * k + 1], a[4 * k + 2], a[4 * k + 3], a[4 * k]);
    const qa = q(i);
    return w === 0 || i + 1 >= this.frames ? qa : qa.slerp(q(i + 1), w);
  }
}

// ---------------------------------------------------------------------------------------------

class Viewer {
  constructor(data, host) {
    this.run = data;
    const d = data.d;
    this.planar = d.dim === 2;
    this.time = data.t0;
    this.playing = false;
    this.speed = 1;

    // The scene's extent: every arm point, target and obstacle of the run.
    const box = new THREE.Box3();
    for (let k = 0; k < data.frames * data.points; ++k) box.expandByPoint(data.vec(d.arm, k));
    for (let k = 0; k < data.frames; ++k) box.expandByPoint(data.vec(d.target, k));
    for (const o of d.obstacles)
      if (o.type === 'sphere') {
        const c = v3(o.center);
        box.expandByPoint(c.clone().addScalar(o.radius)).expandByPoint(c.clone().addScalar(-o.radius));
      }
    if (d.links) {  // the arm's shapes around each body's path
      const reach = new Map();
      for (const s of d.links) reach.set(s.body, Math.max(reach.get(s.body) || 0, linkReach(s)));
      const p = new THREE.Vector3(), q = new THREE.Quaternion();
      const stride = Math.max(1, Math.floor(data.frames / 200));
      for (let i = 0; i < data.frames; i += stride)
        d.link_bodies.forEach((b, k) => {
          data.bodyPose(i, 0, k, p, q);
          box.expandByPoint(p.clone().addScalar(reach.get(b))).expandByPoint(
            p.clone().addScalar(-reach.get(b)));
        });
    }
    const size = Math.max(box.getSize(new THREE.Vector3()).length(), 0.1);
    const centre = box.getCenter(new THREE.Vector3());
    this.size = size;

    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(COLOURS.background);
    host.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(1, -2, 3);
    this.scene.add(sun);

    this.camera = new THREE.PerspectiveCamera(40, 1, size / 200, size * 50);
    if (this.planar) {
      centre.z = 0;
      this.camera.up.set(0, 1, 0);
      this.camera.position.set(centre.x, centre.y, size * 1.6);
    } else {
      this.camera.up.set(0, 0, 1);
      const k = d.links ? 0.75 : 1;  // an arm from a file: its extent is the arm's own, closer
      this.camera.position.set(centre.x + k * size * 0.75, centre.y - k * size * 1.1,
                               centre.z + k * size * 0.7);
    }
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(centre);
    this.controls.update();
    this.home = { centre: centre.clone(), position: this.camera.position.clone(),
                  up: this.camera.up.clone() };
    this.controls.addEventListener('change', () => this.render());

    this.addGround(box, size);
    this.addPaths();
    this.addArm();
    this.obstacles = [];
    this.unknownShapes = [];
    for (const o of d.obstacles) {
      const b = buildObstacle(o, this.planar, size, d.range);
      if (b) {
        this.obstacles.push(b);
        this.scene.add(b.object);
      } else {
        this.unknownShapes.push(String(o.type));
      }
    }
    // Closest-point pairs: buffers for the most pairs of any frame, drawn up to this frame's.
    let most = 0;
    for (const p of d.pairs) most = Math.max(most, p ? p.length / (2 * d.dim) : 0);
    this.pairBuffer = new THREE.BufferAttribute(new Float32Array(Math.max(most, 1) * 6), 3);
    this.dotBuffer = new THREE.BufferAttribute(new Float32Array(Math.max(most, 1) * 3), 3);
    const lines = new THREE.BufferGeometry().setAttribute('position', this.pairBuffer);
    const dots = new THREE.BufferGeometry().setAttribute('position', this.dotBuffer);
    this.pairLines = new THREE.LineSegments(lines,
                                            new THREE.LineBasicMaterial({ color: COLOURS.pair }));
    this.pairDots = new THREE.Points(dots, new THREE.PointsMaterial({ color: COLOURS.pair,
                                                                      size: 7,
                                                                      sizeAttenuation: false }));
    this.pairLines.frustumCulled = false;
    this.pairDots.frustumCulled = false;
    this.scene.add(this.pairLines, this.pairDots);

    window.addEventListener('resize', () => this.resize());
    this.resize();
  }

  addGround(box, size) {
    const step = Math.pow(10, Math.floor(Math.log10(size / 4)));
    const extent = Math.ceil((size * 1.2) / step) * step * 2;
    const grid = new THREE.GridHelper(extent, Math.round(extent / step), 0xc9ccd1, 0xdfe1e5);
    grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; ours is the x-y plane
    grid.position.set(0, 0, this.planar ? -0.001 * size : 0);
    this.scene.add(grid);
    const axes = new THREE.AxesHelper(step);
    this.scene.add(axes);
  }

  addPaths() {
    const r = this.run, d = r.d;
    const tool = [];
    for (let i = 0; i < r.frames; ++i) tool.push(r.tool(i));
    const g = new THREE.BufferGeometry().setFromPoints(tool);
    this.scene.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color: COLOURS.pathAhead })));
    this.pathDone = new THREE.Line(g.clone(),
                                   new THREE.LineBasicMaterial({ color: COLOURS.pathDone }));
    this.scene.add(this.pathDone);
    if (!this.planar) {  // the path's shadow on the floor, for depth
      const shadow = tool.map((p) => new THREE.Vector3(p.x, p.y, 0));
      this.scene.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(shadow),
                                    new THREE.LineBasicMaterial({ color: 0xc4c8ce })));
    }

    const dot = (colour, radius) => new THREE.Mesh(
      new THREE.SphereGeometry(radius, 20, 14), new THREE.MeshLambertMaterial({ color: colour }));
    const rad = this.size * 0.008;
    this.startDot = dot(COLOURS.start, rad);
    this.startDot.position.copy(v3(d.start));
    this.scene.add(this.startDot);
    this.targetDot = dot(COLOURS.target, rad * 1.3);
    this.scene.add(this.targetDot);
    // Poses: the tool's and the target's frames (x red, y green, z blue).
    const axes = d.links ? 0.1 : 0.06;  // an arm from a file: the frames show past the hand
    this.toolFrame = d.tool_quat ? new THREE.AxesHelper(this.size * axes) : null;
    this.targetFrame = d.target_quat ? new THREE.AxesHelper(this.size * axes * 1.3) : null;
    for (const f of [this.toolFrame, this.targetFrame]) if (f) this.scene.add(f);

    // The target's path when it moves (dashed).
    let moves = false;
    const first = r.target(0, 0);
    const tpts = [];
    for (let i = 0; i < r.frames; ++i) {
      const p = r.target(i, 0);
      if (p.distanceTo(first) > 1e-9) moves = true;
      tpts.push(p);
    }
    if (moves) {
      const tl = new THREE.Line(new THREE.BufferGeometry().setFromPoints(tpts),
                                new THREE.LineDashedMaterial({ color: COLOURS.target,
                                                               dashSize: this.size / 80,
                                                               gapSize: this.size / 80 }));
      tl.computeLineDistances();
      this.scene.add(tl);
    }
  }

  addArm() {
    if (this.run.d.links) {
      this.addLinks();
      return;
    }
    const r = this.run;
    const thick = this.size * 0.006;
    this.links = [];
    this.joints = [];
    const linkMat = new THREE.MeshLambertMaterial({ color: COLOURS.link });
    const jointMat = new THREE.MeshLambertMaterial({ color: COLOURS.joint });
    const cyl = new THREE.CylinderGeometry(thick, thick, 1, 16);
    cyl.translate(0, 0.5, 0);  // from the origin along +y, unit length
    for (let k = 0; k + 1 < r.points; ++k) {
      const m = new THREE.Mesh(cyl, linkMat);
      this.links.push(m);
      this.scene.add(m);
    }
    for (let k = 0; k < r.points; ++k) {
      const last = k === r.points - 1;
      const m = new THREE.Mesh(
        this.planar ? new THREE.CylinderGeometry(thick * 2.6, thick * 2.6, thick, 32)
                    : new THREE.SphereGeometry(thick * 2.2, 24, 16),
        last ? new THREE.MeshLambertMaterial({ color: COLOURS.tool }) : jointMat);
      if (this.planar) m.rotation.x = Math.PI / 2;  // a disc in the x-y plane
      this.joints.push(m);
      this.scene.add(m);
    }
  }

  // An arm from a file: its collision shapes, one group per body that carries shapes (posed per
  // frame), the base's shapes fixed; a dot at the tool point.
  addLinks() {
    const d = this.run.d;
    // See-through, so that the tool point, the target and the path inside the hand show.
    // One material per link of the file, so that the closest link can be told by its colour.
    this.linkMaterials = new Map();
    const materialOf = (link) => {
      if (!this.linkMaterials.has(link))
        this.linkMaterials.set(link, new THREE.MeshLambertMaterial({
          color: COLOURS.linkShape, transparent: true, opacity: 0.6, depthWrite: false }));
      return this.linkMaterials.get(link);
    };
    const base = new THREE.Group();
    this.scene.add(base);
    this.bodyGroups = d.link_bodies.map(() => {
      const g = new THREE.Group();
      this.scene.add(g);
      return g;
    });
    this.linkMeshes = 0;
    for (const s of d.links) {
      const mesh = linkMesh(s, materialOf(s.link));
      if (!mesh) {
        this.unknownLinks = (this.unknownLinks || 0) + 1;
        continue;
      }
      const k = d.link_bodies.indexOf(s.body);
      (s.body < 0 || k < 0 ? base : this.bodyGroups[k]).add(mesh);
      ++this.linkMeshes;
    }
    this.toolDot = new THREE.Mesh(new THREE.SphereGeometry(this.size * 0.008, 20, 14),
                                  new THREE.MeshLambertMaterial({ color: COLOURS.tool }));
    this.scene.add(this.toolDot);
  }

  // Camera presets: the initial view, or along an axis (top: down z, front: along +y, side:
  // along -x), at the initial distance.
  look(preset) {
    const h = this.home;
    const dist = h.position.distanceTo(h.centre);
    const dirs = { top: [0, 0, 1, 0, 1, 0], front: [0, -1, 0, 0, 0, 1], side: [1, 0, 0, 0, 0, 1] };
    if (preset in dirs) {
      const [x, y, z, ux, uy, uz] = dirs[preset];
      this.camera.up.set(ux, uy, uz);
      this.camera.position.copy(h.centre).add(new THREE.Vector3(x, y, z).multiplyScalar(dist));
    } else {
      this.camera.up.copy(h.up);
      this.camera.position.copy(h.position);
    }
    this.controls.target.copy(h.centre);
    this.camera.lookAt(h.centre);
    this.controls.dispose();
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(h.centre);
    this.controls.addEventListener('change', () => this.render());
    this.controls.update();
    this.render();
  }

  resize() {
    const w = window.innerWidth, h = window.innerHeight;
    this.renderer.setSize(w, h);
    // Centre the scene in the room the info box (top left) and the bar (bottom) leave.
    this.camera.setViewOffset(w, h, -Math.min(170, 0.15 * w), -Math.min(40, 0.05 * h), w, h);
    this.camera.aspect = w / Math.max(h, 1);
    this.camera.updateProjectionMatrix();
    this.render();
  }

  // Poses everything at time t and draws.
  setTime(t) {
    const r = this.run, d = r.d;
    this.time = Math.min(Math.max(t, r.t0), r.t1);
    const [i, w] = r.locate(this.time);
    const up = new THREE.Vector3(0, 1, 0);
    const pts = [];
    for (let k = 0; k < r.points; ++k) pts.push(r.armPoint(i, w, k));
    if (this.bodyGroups) {
      this.bodyGroups.forEach((g, k) => r.bodyPose(i, w, k, g.position, g.quaternion));
      this.toolDot.position.copy(pts[r.points - 1]);
      const c = d.closest_link ? d.closest_link[i] : -1;
      this.closestLink = c >= 0 ? d.closest_links[c] : null;
      for (const [link, m] of this.linkMaterials)
        m.color.setHex(link === this.closestLink ? COLOURS.closeLink : COLOURS.linkShape);
    }
    for (let k = 0; this.joints && k < r.points; ++k) this.joints[k].position.copy(pts[k]);
    for (let k = 0; this.links && k + 1 < r.points; ++k) {
      const m = this.links[k];
      const dir = pts[k + 1].clone().sub(pts[k]);
      const len = dir.length();
      m.visible = len > 1e-9;
      if (!m.visible) continue;
      m.position.copy(pts[k]);
      m.quaternion.setFromUnitVectors(up, dir.multiplyScalar(1 / len));
      m.scale.set(1, len, 1);
    }
    this.targetDot.position.copy(r.target(i, w));
    if (this.toolFrame) {
      this.toolFrame.position.copy(pts[r.points - 1]);
      this.toolFrame.quaternion.copy(r.quat('tool_quat', i, w));
    }
    if (this.targetFrame) {
      this.targetFrame.position.copy(this.targetDot.position);
      this.targetFrame.quaternion.copy(r.quat('target_quat', i, w));
    }
    this.pathDone.geometry.setDrawRange(0, i + 1);
    for (const o of this.obstacles) o.update(this.time);

    // [a, b, a, b, ...]: a on the arm, b on the obstacle (dotted).
    const pair = d.pairs[i] || [];
    const n = Math.floor(pair.length / (2 * r.dim));
    for (let k = 0; k < 2 * n; ++k) {
      const o = k * r.dim;
      const x = pair[o], y = pair[o + 1], z = r.dim === 3 ? pair[o + 2] : 0;
      this.pairBuffer.setXYZ(k, x, y, z);
      if (k % 2 === 1) this.dotBuffer.setXYZ((k - 1) / 2, x, y, z);
    }
    this.pairBuffer.needsUpdate = true;
    this.dotBuffer.needsUpdate = true;
    this.pairLines.geometry.setDrawRange(0, 2 * n);
    this.pairDots.geometry.setDrawRange(0, n);
    this.pairsShown = n;

    if (this.onTime) this.onTime(this.time, i);
    this.render();
  }

  render() { this.renderer.render(this.scene, this.camera); }
}

// ---------------------------------------------------------------------------------------------
// The page: info box, legend, the play bar; #t=SECONDS.

function hashTime() {
  const m = /(?:^#|&)t=([-+0-9.eE]+)/.exec(window.location.hash);
  if (!m) return null;
  const t = Number(m[1]);
  return Number.isFinite(t) ? t : null;
}

function main() {
  const state = { ready: false, time: 0, duration: 0, error: null, frames: 0, links: 0 };
  window.impnavView = state;
  const style = document.createElement('style');
  style.textContent = CSS;
  document.head.appendChild(style);

  const raw = document.getElementById('impnav-run');
  const run = new RunData(JSON.parse(raw.textContent));
  const d = run.d;
  state.duration = run.t1;
  state.frames = run.frames;

  const host = el('div', { id: 'view' });
  document.body.appendChild(host);
  const viewer = new Viewer(run, host);
  state.links = viewer.linkMeshes || 0;

  // Info box.
  const info = el('div', { id: 'info' });
  info.appendChild(el('h1', {}, `${d.name} (${d.robot})`));
  if (d.description) {
    const more = el('details');
    more.append(el('summary', {}, 'about this run'), el('p', {}, d.description));
    info.appendChild(more);
  }
  const outcome = [];
  if (d.reached === true) outcome.push(`reached at t = ${fmt(d.time_to_reach, 2)} s`);
  else if (d.reached === false) outcome.push('never reached the target');
  if (d.final_error !== null && d.final_error !== undefined)
    outcome.push(`final error ${fmt(d.final_error * 1000, 2)} mm`);
  if (d.min_clearance !== null && d.min_clearance !== undefined)
    outcome.push(`min clearance ${fmt(d.min_clearance * 1000, 1)} mm`);
  if (outcome.length) info.appendChild(el('p', {}, outcome.join('; ')));
  if (d.error)
    info.appendChild(el('p', { class: 'bad' },
                        `stopped at t = ${fmt(d.error.time, 3)} s: ${d.error.reason}`));
  if (viewer.unknownLinks)
    info.appendChild(el('p', { class: 'bad' },
                        `not drawn: ${viewer.unknownLinks} link shapes of an unknown type`));
  if (viewer.unknownShapes.length)
    info.appendChild(el('p', { class: 'bad' },
                        `not drawn (unknown shape): ${viewer.unknownShapes.join(', ')}`));
  const legend = el('p', { id: 'legend' });
  const item = (colour, text) => {
    const s = el('span');
    const i = el('i');
    i.style.background = `#${colour.toString(16).padStart(6, '0')}`;
    s.append(i, text);
    legend.appendChild(s);
  };
  item(d.links ? COLOURS.linkShape : COLOURS.link, d.links ? 'arm (collision shapes)' : 'arm');
  if (d.closest_link) item(COLOURS.closeLink, 'the link closest to an obstacle');
  item(COLOURS.pathDone, 'tool path');
  item(COLOURS.start, 'start');
  item(COLOURS.target, 'target');
  if (d.obstacles.length) item(COLOURS.obstacle, 'obstacle');
  if (d.tool_quat || d.target_quat) {
    const s = el('span', {}, 'frames: tool, target (larger): x red, y green, z blue');
    legend.appendChild(s);
  }
  if (d.pairs.some((p) => p && p.length)) item(COLOURS.pair, 'closest points (field acting)');
  info.appendChild(legend);
  document.body.appendChild(info);

  // Play bar.
  const bar = el('div', { id: 'bar' });
  const play = el('button', { id: 'play', type: 'button' }, 'Play');
  const slider = el('input', { id: 'time', type: 'range', min: String(run.t0),
                               max: String(run.t1), step: 'any', value: String(run.t0),
                               'aria-label': 'time' });
  const speed = el('select', { id: 'speed', 'aria-label': 'speed' });
  for (const s of [0.1, 0.25, 0.5, 1, 2, 4, 8]) {
    const o = el('option', { value: String(s) }, `${s}×`);
    if (s === 1) o.selected = true;
    speed.appendChild(o);
  }
  const camera = el('select', { id: 'camera', 'aria-label': 'view from' });
  for (const [v, text] of [['home', 'view: start'], ['top', 'view: top'],
                           ['front', 'view: front'], ['side', 'view: side']])
    camera.appendChild(el('option', { value: v }, text));
  camera.addEventListener('change', () => viewer.look(camera.value));
  const clock = el('span', { id: 'clock' });
  const status = el('span', { id: 'state' });
  bar.append(play, slider, clock, speed);
  if (!viewer.planar) bar.append(camera);  // a planar run is seen from the top
  bar.append(status);
  document.body.appendChild(bar);

  const digits = run.t1 >= 100 ? 1 : 2;
  viewer.onTime = (t, i) => {
    state.time = t;
    state.pairs = viewer.pairsShown;
    slider.value = String(t);
    clock.textContent = `t = ${t.toFixed(digits)} / ${run.t1.toFixed(digits)} s`;
    const c = d.clearance[i];
    status.textContent = `${d.modes[d.mode[i]] ?? ''}` +
      (c === null || c === undefined ? '' : `, clearance ${(c * 1000).toFixed(1)} mm`) +
      (viewer.closestLink ? ` (${viewer.closestLink})` : '');
  };

  let last = null;
  const tick = (now) => {
    if (!viewer.playing) return;
    if (last !== null) {
      const t = viewer.time + ((now - last) / 1000) * viewer.speed;
      if (t >= run.t1) {
        viewer.setTime(run.t1);
        setPlaying(false);
        return;
      }
      viewer.setTime(t);
    }
    last = now;
    requestAnimationFrame(tick);
  };
  const setPlaying = (on) => {
    viewer.playing = on;
    play.textContent = on ? 'Pause' : 'Play';
    last = null;
    if (on) {
      if (viewer.time >= run.t1) viewer.setTime(run.t0);
      requestAnimationFrame(tick);
    }
  };
  play.addEventListener('click', () => setPlaying(!viewer.playing));
  slider.addEventListener('input', () => {
    setPlaying(false);
    viewer.setTime(Number(slider.value));
  });
  speed.addEventListener('change', () => { viewer.speed = Number(speed.value); });
  // Keys: space plays or pauses; the arrows step one frame back or on.
  window.addEventListener('keydown', (e) => {
    if (e.target !== document.body) return;
    if (e.key === ' ') {
      e.preventDefault();
      setPlaying(!viewer.playing);
    } else if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
      e.preventDefault();
      setPlaying(false);
      const [i, w] = run.locate(viewer.time);
      const k = e.key === 'ArrowRight' ? i + 1 : (w > 0 ? i : i - 1);
      viewer.setTime(run.t[Math.min(Math.max(k, 0), run.frames - 1)]);
    }
  });
  window.addEventListener('hashchange', () => {
    const t = hashTime();
    if (t !== null) {
      setPlaying(false);
      viewer.setTime(t);
    }
  });

  const t = hashTime();
  viewer.setTime(t === null ? run.t0 : t);
  state.ready = true;
  document.body.dataset.ready = '1';
  if (t === null) setPlaying(true);  // opened plainly: play from the start
}

try {
  main();
} catch (e) {
  if (window.impnavView) window.impnavView.error = String(e && e.message ? e.message : e);
  const p = document.createElement('pre');
  p.textContent = `impnav view: ${e && e.message ? e.message : e}`;
  document.body.appendChild(p);
  console.error(e);
}
