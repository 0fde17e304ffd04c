// The report.html viewer (docs/viewer.md): the scene from results.h5 (written into the page by
// scripts/report_html.py) drawn with three.js, the arm animated along a tour. The world is z-up, as
// robotour's: one three.js group per joint frame, its fixed placement then its rotation about the
// joint axis by q_j, so the arm is the model's forward kinematics.
import * as THREE from '@THREE@';
import { OrbitControls } from '@ORBIT@';

const data = JSON.parse(document.getElementById("robotour-data").textContent);
const $ = (id) => document.getElementById(id);

function floats(b64) {
  const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  return new Float32Array(bytes.buffer);
}
function ints(b64, Type) {
  const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  return new Type(bytes.buffer);
}
const vec = (a) => new THREE.Vector3(a[0], a[1], a[2]);
function matrixOf(rotation, translation) {  // rotation row-major [3][3]
  const r = rotation, t = translation || [0, 0, 0];
  return new THREE.Matrix4().set(r[0][0], r[0][1], r[0][2], t[0], r[1][0], r[1][1], r[1][2], t[1],
                                 r[2][0], r[2][1], r[2][2], t[2], 0, 0, 0, 1);
}

// ---- scene
THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
const view = $("view");
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f4);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8890a0, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(3, -2, 5);
scene.add(sun);

const points = data.points.map(vec);
const box = new THREE.Box3().setFromPoints(points.concat([new THREE.Vector3(0, 0, 0)]));
const size = Math.max(0.5, box.getSize(new THREE.Vector3()).length());
const centre = box.getCenter(new THREE.Vector3());
const camera = new THREE.PerspectiveCamera(45, 1, size / 100, size * 50);
camera.position.copy(centre).add(new THREE.Vector3(-1.2 * size, -1.6 * size, 0.9 * size));
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.copy(centre);
controls.update();
const grid = new THREE.GridHelper(2 * size, 20, 0xb0b0b0, 0xd8d8d8);
grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; the floor is x-y
scene.add(grid);
scene.add(new THREE.AxesHelper(size / 6));

// ---- shapes: box, cylinder (axis z), sphere, mesh; as /cell describes them
const obstacleMaterial = new THREE.MeshStandardMaterial({ color: 0x8d6e63, transparent: true, opacity: 0.75 });
const linkMaterial = new THREE.MeshStandardMaterial({ color: 0xff8a3d, metalness: 0.1, roughness: 0.6 });
function shapeMesh(s, material) {
  let geometry;
  const p = s.parameters;
  if (s.kind === "box") geometry = new THREE.BoxGeometry(p[0], p[1], p[2]);
  else if (s.kind === "cylinder") geometry = new THREE.CylinderGeometry(p[0], p[0], p[1], 32).rotateX(Math.PI / 2);
  else if (s.kind === "sphere") geometry = new THREE.SphereGeometry(p[0], 32, 16);
  else if (s.kind === "mesh") {
    geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.BufferAttribute(floats(s.vertices), 3));
    geometry.setIndex(new THREE.BufferAttribute(ints(s.triangles, Uint32Array), 1));
    geometry.computeVertexNormals();
  } else throw new Error("unknown shape kind " + s.kind);
  const mesh = new THREE.Mesh(geometry, material);
  mesh.matrixAutoUpdate = false;
  mesh.matrix.copy(matrixOf(s.rotation, s.translation));
  mesh.name = s.name;
  return mesh;
}
for (const o of data.obstacles) scene.add(shapeMesh(o, obstacleMaterial));

// Planes: large translucent quads through their point, facing their normal.
for (const pl of data.planes) {
  const quad = new THREE.Mesh(new THREE.PlaneGeometry(1.5 * size, 1.5 * size),
    new THREE.MeshBasicMaterial({ color: 0x4f8fd8, transparent: true, opacity: 0.18, side: THREE.DoubleSide, depthWrite: false }));
  quad.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), vec(pl.normal).normalize());
  const n = vec(pl.normal).normalize();
  const p0 = vec(pl.point);
  quad.position.copy(centre.clone().sub(n.clone().multiplyScalar(centre.clone().sub(p0).dot(n))));
  scene.add(quad);
}

// Task points (one instanced mesh) and their surface normals (one set of line segments): two draw
// calls however many points, so a 10,000-point page still renders quickly.
{
  const dots = new THREE.InstancedMesh(new THREE.SphereGeometry(size / 150, 12, 8),
                                       new THREE.MeshStandardMaterial({ color: 0x222222 }), points.length);
  const m = new THREE.Matrix4();
  points.forEach((p, i) => dots.setMatrixAt(i, m.makeTranslation(p.x, p.y, p.z)));
  scene.add(dots);
  const ends = [];
  points.forEach((p, i) => {
    if (!data.normals[i]) return;
    const e = vec(data.normals[i]).normalize().multiplyScalar(size / 15).add(p);
    ends.push(p.x, p.y, p.z, e.x, e.y, e.z);
  });
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(ends), 3));
  scene.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: 0x2e7d32 })));
}

// ---- the arm
const frames = [];  // per joint: {fixed, turn, axis}
let tipObject = null;
if (data.joints) {
  let parent = scene;
  const J = data.joints;
  for (let j = 0; j < J.origin.length; ++j) {
    const fixed = new THREE.Group();
    fixed.matrixAutoUpdate = false;
    fixed.matrix.copy(matrixOf(J.rotation[j], J.origin[j]));
    const turn = new THREE.Group();
    fixed.add(turn);
    parent.add(fixed);
    frames.push({ fixed, turn, axis: vec(J.axis[j]).normalize() });
    parent = turn;
  }
  const bodies = [scene].concat(frames.map((f) => f.turn));
  if (data.links.length) {
    for (const l of data.links) bodies[l.body + 1].add(shapeMesh(l, linkMaterial));
  } else {
    // No link geometry: a cylinder from each joint origin to the next joint's, and to the tip.
    const radius = size / 90;
    const rod = (parent, a, b) => {
      const d = b.clone().sub(a);
      if (d.length() < 1e-9) return;
      const c = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, d.length(), 16), linkMaterial);
      c.position.copy(a.clone().add(b).multiplyScalar(0.5));
      c.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.clone().normalize());
      parent.add(c);
    };
    rod(scene, new THREE.Vector3(0, 0, 0), vec(J.origin[0]));
    for (let j = 0; j < frames.length; ++j) {
      const next = j + 1 < frames.length ? vec(J.origin[j + 1]) : vec(data.tip);
      // joint j+1's origin is given in joint j's frame (before joint j+1's own fixed rotation)
      rod(frames[j].turn, new THREE.Vector3(0, 0, 0), next);
      const hub = new THREE.Mesh(new THREE.CylinderGeometry(radius * 1.6, radius * 1.6, radius * 4, 20),
                                 new THREE.MeshStandardMaterial({ color: 0x555555 }));
      hub.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), frames[j].axis);
      frames[j].turn.add(hub);
    }
  }
  tipObject = new THREE.Mesh(new THREE.SphereGeometry(size / 110, 12, 8), new THREE.MeshStandardMaterial({ color: 0xd32f2f }));
  tipObject.position.copy(vec(data.tip));
  frames[frames.length - 1].turn.add(tipObject);
}
function setPose(q) {
  for (let j = 0; j < frames.length; ++j) frames[j].turn.quaternion.setFromAxisAngle(frames[j].axis, q[j]);
}

// ---- tours
const dof = data.joints ? data.joints.origin.length : (data.configurations[0] || []).length;
function colour(x) {  // 0 → blue, 0.5 → green, 1 → red: the transfer's time within the tour's range
  return new THREE.Color().setHSL((1 - x) * 0.66, 0.85, 0.45);
}
// A time or length, or "∞" where it is not finite (an infeasible transfer, written as null).
const shown = (x, digits) => (Number.isFinite(x) ? x.toFixed(digits) : "∞");

const tours = {};
for (const [name, t] of Object.entries(data.tours)) {
  const tour = { name, info: t, group: new THREE.Group() };
  const times = t.transfer_times.filter(Number.isFinite);
  const lo = Math.min(...times), hi = Math.max(...times);
  // An infeasible transfer takes the slowest colour.
  tour.colourOf = (i) =>
    colour(!Number.isFinite(t.transfer_times[i]) ? 1 : hi > lo ? (t.transfer_times[i] - lo) / (hi - lo) : 0.5);
  if (t.motion) {
    tour.t = floats(t.motion.t);
    tour.segment = ints(t.motion.segment, Int32Array);
    tour.q = floats(t.motion.q);
    tour.tip = floats(t.motion.tip);
    tour.duration = tour.t[tour.t.length - 1];
  } else {  // a baseline without sampled motion (an infeasible transfer): straight lines, no animation
    const cfg = t.configs, n = cfg.length, legs = data.closed ? n : n - 1;
    const tip = [], seg = [];
    for (let i = 0; i < legs; ++i) {
      for (const p of [data.points[data.config_point[cfg[i]]], data.points[data.config_point[cfg[(i + 1) % n]]]]) {
        tip.push(...p);
        seg.push(i);
      }
    }
    tour.tip = new Float32Array(tip);
    tour.segment = new Int32Array(seg);
    tour.t = null;
    tour.duration = 0;
  }
  const positions = tour.tip, count = positions.length / 3;
  const colours = new Float32Array(3 * count);
  for (let k = 0; k < count; ++k) tour.colourOf(tour.segment[k]).toArray(colours, 3 * k);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute("color", new THREE.BufferAttribute(colours, 3));
  tour.line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
  tour.group.add(tour.line);
  // The current transfer: drawn again on top, in black.
  tour.highlight = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x000000, depthTest: false }));
  tour.highlight.renderOrder = 2;
  tour.group.add(tour.highlight);
  // Where each transfer starts in the samples and in time.
  tour.first = [];
  for (let k = 0; k < tour.segment.length; ++k) if (tour.first[tour.segment[k]] === undefined) tour.first[tour.segment[k]] = k;
  tours[name] = tour;
}

// ---- state, controls, table
const hash = new URLSearchParams(location.hash.replace(/^#/, ""));
let current = tours[hash.get("tour")] ? hash.get("tour") : "min_time";
let time = 0, playing = !hash.has("t"), speed = 1, lastFrame = null, shownSegment = -1;
const tourSelect = $("tour");
for (const name of Object.keys(tours)) {
  const t = tours[name].info;
  const o = document.createElement("option");
  o.value = name;
  o.textContent = `${name} (${shown(t.total_time, 4)} s, ${shown(t.path_length, 3)} m)`;
  tourSelect.appendChild(o);
}
tourSelect.value = current;
$("title").textContent = `${data.job}: ${data.robot}, ${data.points.length} points`;

function buildTable() {
  const tour = tours[current], t = tour.info, cfg = t.configs, n = cfg.length;
  const body = $("transfers");
  body.textContent = "";
  const label = (c) => `P${data.config_point[c] + 1}`;
  const rows = [];
  for (let i = 0; i < t.transfer_times.length; ++i) {
    const tr = document.createElement("tr");
    const sw = `<span class="swatch" style="background:#${tour.colourOf(i).getHexString()}"></span>`;
    tr.innerHTML = `<td>${sw}${i + 1}</td><td>${label(cfg[i])}</td><td>${label(cfg[(i + 1) % n])}</td>` +
                   `<td>${shown(t.transfer_times[i], 4)}</td><td>${shown(t.transfer_lengths[i], 3)}</td>`;
    tr.addEventListener("click", () => jumpTo(i));
    rows.push(tr);
  }
  body.append(...rows);
  tour.rows = rows;
}
function jumpTo(i) {
  const tour = tours[current];
  if (tour.t) time = tour.t[tour.first[i]];
  playing = false;
  showSegment(i, true);
  update();
}
function selectTour(name) {
  current = name;
  for (const [n, t] of Object.entries(tours)) {
    t.group.visible = n === name;
    if (!t.group.parent) scene.add(t.group);
  }
  time = Math.min(time, tours[name].duration);
  shownSegment = -1;
  buildTable();
  $("legend").innerHTML = `tool-tip path coloured by transfer time: <span style="color:#${colour(0).getHexString()}">fastest</span> → ` +
                          `<span style="color:#${colour(1).getHexString()}">slowest</span>; black: the current transfer` +
                          (tours[name].t ? "" : " (this tour has no sampled motion: straight lines, no animation)");
  update();
}
tourSelect.addEventListener("change", () => selectTour(tourSelect.value));
$("play").addEventListener("click", () => { playing = !playing; lastFrame = null; update(); });
$("speed").addEventListener("change", (e) => { speed = Number(e.target.value); });
$("scrub").addEventListener("input", (e) => {
  playing = false;
  time = Number(e.target.value) / 10000 * tours[current].duration;
  update();
});

function sampleIndex(tour, t) {  // last sample with time <= t
  let lo = 0, hi = tour.t.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (tour.t[mid] <= t) lo = mid; else hi = mid - 1;
  }
  return lo;
}
function showSegment(i, scroll) {
  const tour = tours[current];
  if (i === shownSegment) return;
  if (tour.rows[shownSegment]) tour.rows[shownSegment].classList.remove("current");
  shownSegment = i;
  const row = tour.rows[i];
  if (row) {
    row.classList.add("current");
    if (scroll) row.scrollIntoView({ block: "nearest" });
  }
  const start = tour.first[i], end = i + 1 < tour.first.length ? tour.first[i + 1] : tour.segment.length;
  tour.highlight.geometry.dispose();
  tour.highlight.geometry = new THREE.BufferGeometry();
  tour.highlight.geometry.setAttribute("position", new THREE.BufferAttribute(tour.tip.slice(3 * start, 3 * end), 3));
}
function update() {
  const tour = tours[current];
  const q = new Array(dof).fill(0);
  let segment = 0;
  if (tour.t) {
    const k = sampleIndex(tour, time), k1 = Math.min(k + 1, tour.t.length - 1);
    const span = tour.t[k1] - tour.t[k], w = span > 0 ? (time - tour.t[k]) / span : 0;
    for (let j = 0; j < dof; ++j) q[j] = (1 - w) * tour.q[k * dof + j] + w * tour.q[k1 * dof + j];
    segment = tour.segment[k];
  } else {
    const c = data.configurations[tour.info.configs[0]];
    for (let j = 0; j < dof; ++j) q[j] = c[j];
  }
  setPose(q);
  showSegment(segment, playing);
  $("scrub").value = tour.duration > 0 ? String(Math.round(10000 * time / tour.duration)) : "0";
  $("play").textContent = playing ? "pause" : "play";
  $("status").textContent = `t = ${time.toFixed(3)} / ${tour.duration.toFixed(3)} s, transfer ${segment + 1} of ${tour.info.transfer_times.length}` +
                            (tour.info.motion && tour.info.motion.decimated_from > tour.info.motion.samples
                               ? ` (animation: ${tour.info.motion.samples} of ${tour.info.motion.decimated_from} samples)` : "");
  document.documentElement.dataset.segment = String(segment);
}

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h, false);
  renderer.domElement.style.width = w + "px";
  renderer.domElement.style.height = h + "px";
  camera.aspect = w / Math.max(1, h);
  camera.updateProjectionMatrix();
}
window.addEventListener("resize", resize);
resize();
selectTour(current);
if (hash.has("t")) {
  time = Math.min(1, Math.max(0, Number(hash.get("t")))) * tours[current].duration;
  update();
}
renderer.setAnimationLoop((now) => {
  if (playing && tours[current].duration > 0) {
    if (lastFrame !== null) time = (time + speed * (now - lastFrame) / 1000) % tours[current].duration;
    lastFrame = now;
    update();
  } else lastFrame = null;
  controls.update();
  renderer.render(scene, camera);
  document.documentElement.dataset.ready = "1";
});
