// The 3D view of a dive (docs/viewer.md): the body's segments about the whole-body centre of
// mass, each as the solids it is made of where the data give them (Yeadon's stadium solids and
// semi-ellipsoid) and as its equivalent-inertia ellipsoid otherwise, the angular momentum fixed
// in space, and an inset of L_B on its sphere in the body frame. The data come from `salto simulate --html`,
// embedded in the page as JSON (apps/html_view.cpp). Space frame W: z up, as in salto.
import {
  BufferGeometry,
  Color,
  ConeGeometry,
  CylinderGeometry,
  DirectionalLight,
  Float32BufferAttribute,
  GridHelper,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  PerspectiveCamera,
  Quaternion,
  Ray,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';

const AXIS_COLOURS = [0xff6b6b, 0x5ad07a, 0x5aaef7]; // body x, y, z
const STAGE_COLOURS = [0xffd166, 0x4cc9f0, 0xf78c6b, 0x9b8cff, 0x7bd88f, 0xff8fab, 0xc9d6ea];
const MOMENTUM_COLOUR = 0xffd166;

const data = JSON.parse(document.getElementById('salto-data').textContent);
const S = data.samples;
const n = S.t.length;
const segments = data.segments;
const duration = data.duration;
const $ = (id) => document.getElementById(id);

// ---------------------------------------------------------------------------------- sampling

// The sample interval [i, i + 1] holding t and the fraction f of the way through it.
function locate(t) {
  if (!(t > S.t[0])) return [0, 0];
  if (t >= S.t[n - 1]) return [n - 2, 1];
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (S.t[mid] <= t) lo = mid;
    else hi = mid;
  }
  return [lo, (t - S.t[lo]) / (S.t[lo + 1] - S.t[lo])];
}

const lerp = (a, b, f) => a + (b - a) * f;
const qa = new Quaternion();
const qb = new Quaternion();

// The body at time t: each segment's centre and axes (quaternion) in W, L_B and the angles.
function stateAt(t) {
  const [i, f] = locate(t);
  const pa = S.pose[i];
  const pb = S.pose[i + 1];
  const poses = segments.map((_, k) => {
    const o = 7 * k;
    const centre = new Vector3(lerp(pa[o], pb[o], f), lerp(pa[o + 1], pb[o + 1], f),
      lerp(pa[o + 2], pb[o + 2], f));
    qa.set(pa[o + 4], pa[o + 5], pa[o + 6], pa[o + 3]);
    qb.set(pb[o + 4], pb[o + 5], pb[o + 6], pb[o + 3]);
    return { centre, axes: new Quaternion().slerpQuaternions(qa, qb, f) };
  });
  const La = S.L[i];
  const Lb = S.L[i + 1];
  qa.set(S.q[i][1], S.q[i][2], S.q[i][3], S.q[i][0]);
  qb.set(S.q[i + 1][1], S.q[i + 1][2], S.q[i + 1][3], S.q[i + 1][0]);
  return {
    t,
    index: f > 0.5 ? i + 1 : i,
    i,
    f,
    poses,
    q_WB: new Quaternion().slerpQuaternions(qa, qb, f),
    L_B: new Vector3(lerp(La[0], Lb[0], f), lerp(La[1], Lb[1], f), lerp(La[2], Lb[2], f)),
    somersault: lerp(S.somersault[i], S.somersault[i + 1], f),
    tilt: lerp(S.tilt[i], S.tilt[i + 1], f),
    twist: lerp(S.twist[i], S.twist[i + 1], f),
  };
}

function stageAt(t) {
  const iv = data.intervals;
  for (let k = 0; k < iv.length; ++k) if (t < iv[k].end || k === iv.length - 1) return k;
  return 0;
}

// ------------------------------------------------------------------------------- the scene

function segmentColour(name, k) {
  const s = name.toLowerCase();
  const side = s.includes('left') ? 'left' : s.includes('right') ? 'right' : '';
  if (s.includes('head') || s.includes('neck')) return 0xf1c9a5;
  if (/arm|hand|wrist|elbow|forearm/.test(s)) return side === 'left' ? 0xef6f6c : 0x4fc38a;
  if (/thigh|shank|leg|foot|knee|calf/.test(s)) return side === 'left' ? 0xc2504d : 0x2f9c6b;
  if (k === 0 || /trunk|thorax|pelvis|torso|abdomen|chest/.test(s)) return 0x5b86e5;
  return [0x9aa8c7, 0xb48ead, 0x88c0d0, 0xebcb8b][k % 4];
}

// ------------------------------------------------------------------------------ the solids

// Points on each half disc of a stadium's outline, both ends included: round to the eye.
const HALF_DISC = 24;

// A closed indexed mesh from flat arrays of positions, normals and triangle indices.
function meshGeometry(positions, normals, indices) {
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(positions, 3));
  g.setAttribute('normal', new Float32BufferAttribute(normals, 3));
  g.setIndex(indices);
  return g;
}

// A stadium solid in its frame F (Yeadon 1990): the stadium `bottom` {r, t} in z = 0 and `top`
// in z = height, each a rectangle of half-length t along x capped by half discs of radius r,
// r and t linear in z. The side is lofted between matching points of the two outlines (every
// outline point moves linearly in z, so the loft is the solid's surface), both ends are capped.
// The side's normals are the surface's own at each outline point: smooth on the round parts,
// and on the straight sides the plane's, where the two meet without a crease.
function stadiumSolidGeometry({ bottom, top, height }) {
  const h = height;
  const dr = h > 0 ? (top.r - bottom.r) / h : 0; // dr/dz
  const dt = h > 0 ? (top.t - bottom.t) / h : 0; // dt/dz
  // the outline, counter-clockwise seen from +z: the half disc about x = +t from angle -90 to
  // 90 degrees, then the one about x = -t from 90 to 270; the straight sides join them
  const outline = [];
  for (const side of [1, -1]) {
    for (let j = 0; j < HALF_DISC; ++j) {
      const a = (side > 0 ? -Math.PI / 2 : Math.PI / 2) + (Math.PI * j) / (HALF_DISC - 1);
      outline.push({ side, c: Math.cos(a), s: Math.sin(a) });
    }
  }
  const m = outline.length;
  const positions = [];
  const normals = [];
  const indices = [];
  const at = ({ side, c, s }, st, z) => [side * st.t + st.r * c, st.r * s, z];
  // the side: bottom and top points k at vertices 2k, 2k + 1. The surface
  // (side t(z) + r(z) cos a, r(z) sin a, z) has the normal (cos a, sin a, -(r' + t' |cos a|)),
  // the same all along each line from bottom to top
  for (const o of outline) {
    const normal = new Vector3(o.c, o.s, -(dr + dt * Math.abs(o.c))).normalize();
    positions.push(...at(o, bottom, 0), ...at(o, top, h));
    normals.push(normal.x, normal.y, normal.z, normal.x, normal.y, normal.z);
  }
  for (let k = 0; k < m; ++k) {
    const b0 = 2 * k;
    const b1 = 2 * ((k + 1) % m);
    indices.push(b0, b1, b0 + 1, b1, b1 + 1, b0 + 1);
  }
  // the end caps, fans about the stadiums' centres (a stadium is convex), facing out
  for (const [st, z, nz] of [[bottom, 0, -1], [top, h, 1]]) {
    const centre = positions.length / 3;
    positions.push(0, 0, z);
    normals.push(0, 0, nz);
    for (const o of outline) {
      positions.push(...at(o, st, z));
      normals.push(0, 0, nz);
    }
    for (let k = 0; k < m; ++k) {
      const p0 = centre + 1 + k;
      const p1 = centre + 1 + ((k + 1) % m);
      if (nz > 0) indices.push(centre, p0, p1);
      else indices.push(centre, p1, p0);
    }
  }
  return meshGeometry(positions, normals, indices);
}

// The upper half (z >= 0) of the ellipsoid with semi-axes (r, r, height) about F's origin, its
// base disc in z = 0 capped. Normals: the ellipsoid's gradient (x / r^2, y / r^2, z / h^2).
function semiEllipsoidGeometry({ r, height }) {
  const h = height;
  const around = 2 * HALF_DISC;
  const rings = 16; // from the top (phi = 0) to the base (phi = 90 degrees)
  const positions = [];
  const normals = [];
  const indices = [];
  for (let i = 0; i <= rings; ++i) {
    const phi = (Math.PI / 2) * (i / rings);
    for (let j = 0; j <= around; ++j) {
      const theta = (2 * Math.PI * j) / around;
      const x = Math.sin(phi) * Math.cos(theta);
      const y = Math.sin(phi) * Math.sin(theta);
      const z = i === rings ? 0 : Math.cos(phi);
      positions.push(r * x, r * y, h * z);
      const normal = new Vector3(x / (r || 1), y / (r || 1), z / (h || 1)).normalize();
      normals.push(normal.x, normal.y, normal.z);
    }
  }
  for (let i = 0; i < rings; ++i) {
    for (let j = 0; j < around; ++j) {
      const a = i * (around + 1) + j; // (phi_i, theta_j); below it b, then c, d round
      const b = a + around + 1;
      indices.push(a, b, a + 1, b, b + 1, a + 1);
    }
  }
  const centre = positions.length / 3;
  positions.push(0, 0, 0);
  normals.push(0, 0, -1);
  for (let j = 0; j < around; ++j) {
    const theta = (2 * Math.PI * j) / around;
    positions.push(r * Math.cos(theta), r * Math.sin(theta), 0);
    normals.push(0, 0, -1);
  }
  for (let j = 0; j < around; ++j) {
    indices.push(centre, centre + 1 + ((j + 1) % around), centre + 1 + j);
  }
  return meshGeometry(positions, normals, indices);
}

// A solid of the data as a geometry in its frame F, or null for a shape this page does not know
function solidGeometry(solid) {
  if (solid.shape === 'stadium_solid') return stadiumSolidGeometry(solid);
  if (solid.shape === 'semi_ellipsoid') return semiEllipsoidGeometry(solid);
  return null;
}

// Per segment, the solids it is drawn as (none: its ellipsoid): each a geometry in F with F's
// placement `matrix` in the segment's drawing frame E (the ellipsoid's axes at the segment's
// centre of mass), and `points`, every vertex in E, for the segment's extent.
const solidParts = segments.map((seg) => {
  const parts = [];
  for (const solid of seg.solids || []) {
    const geometry = solidGeometry(solid);
    if (!geometry) continue;
    const matrix = new Matrix4().compose(new Vector3(...solid.p),
      new Quaternion(solid.q[1], solid.q[2], solid.q[3], solid.q[0]).normalize(),
      new Vector3(1, 1, 1));
    parts.push({ name: solid.name, geometry, matrix });
  }
  return parts;
});
const solidPoints = solidParts.map((parts) => parts.flatMap(({ geometry, matrix }) => {
  const p = geometry.getAttribute('position');
  const points = [];
  for (let i = 0; i < p.count; ++i) points.push(new Vector3().fromBufferAttribute(p, i).applyMatrix4(matrix));
  return points;
}));
const solidCount = solidParts.reduce((sum, parts) => sum + parts.length, 0);

// how far a segment reaches from its centre of mass: its farthest solid vertex, or its
// ellipsoid's largest semi-axis
const segmentReach = segments.map((seg, j) => (solidParts[j].length
  ? Math.max(...solidPoints[j].map((v) => v.length())) : Math.max(...seg.radii)));

// the size of the scene: the farthest point of a segment from the centre of mass over the flight
let reach = 0;
for (let k = 0; k < n; ++k) {
  segments.forEach((seg, j) => {
    const p = S.pose[k];
    const r = Math.hypot(p[7 * j], p[7 * j + 1], p[7 * j + 2]) + segmentReach[j];
    reach = Math.max(reach, r);
  });
}
if (!(reach > 0)) reach = 1;

const canvas = $('view');
let renderer;
try {
  renderer = new WebGLRenderer({ canvas, antialias: true, alpha: true, preserveDrawingBuffer: true });
} catch (e) {
  throw new Error('WebGL is not available in this browser: ' + (e && e.message ? e.message : e));
}
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.setClearColor(0x000000, 0);

const scene = new Scene();
scene.add(new HemisphereLight(0xe4ecff, 0x3a3046, 1.6));
const key = new DirectionalLight(0xffffff, 2.2);
key.position.set(2, -3, 5);
scene.add(key);
const rim = new DirectionalLight(0x9fb8ff, 0.9);
rim.position.set(-3, 4, -1);
scene.add(rim);

const camera = new PerspectiveCamera(35, 1, reach * 0.02, reach * 60);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = true;
controls.dampingFactor = 0.12;
controls.minDistance = reach * 1.2;
controls.maxDistance = reach * 20;

// half the smaller field of view, across or up: the body fits both ways at reach / sin of it
function fitAngle() {
  const half = (camera.fov * Math.PI) / 360;
  return Math.min(half, Math.atan(Math.tan(half) * camera.aspect));
}

function setView(azimuthDeg, elevationDeg, zoom = 1) {
  const az = (azimuthDeg * Math.PI) / 180;
  const el = (elevationDeg * Math.PI) / 180;
  const d = (reach / Math.sin(fitAngle())) * 1.12 * zoom;
  camera.position.set(d * Math.cos(el) * Math.cos(az), d * Math.cos(el) * Math.sin(az),
    d * Math.sin(el));
  controls.target.set(0, 0, 0);
  controls.update();
}

// A solid arrow from `origin` along the unit vector `dir`: a shaft and a cone, shaded.
const shaftGeometry = new CylinderGeometry(1, 1, 1, 16, 1).translate(0, 0.5, 0);
const coneGeometry = new ConeGeometry(1, 1, 24, 1).translate(0, 0.5, 0);
function makeArrow(dir, length, colour, thickness, origin = new Vector3()) {
  const arrow = new Group();
  const material = new MeshStandardMaterial({ color: colour, roughness: 0.45, metalness: 0.1 });
  const headLength = Math.min(thickness * 7, length * 0.3);
  const shaft = new Mesh(shaftGeometry, material);
  shaft.scale.set(thickness, length - headLength, thickness);
  const head = new Mesh(coneGeometry, material);
  head.scale.set(thickness * 2.6, headLength, thickness * 2.6);
  head.position.y = length - headLength;
  arrow.add(shaft, head);
  arrow.position.copy(origin);
  arrow.quaternion.setFromUnitVectors(new Vector3(0, 1, 0), dir);
  return arrow;
}

// the segments: each a group of its solids, or a unit sphere scaled to its ellipsoid's
// semi-axes; either way posed in its drawing frame E
const sphere = new SphereGeometry(1, 48, 32);
const meshes = segments.map((seg, k) => {
  const material = new MeshStandardMaterial({
    color: segmentColour(seg.name, k), roughness: 0.55, metalness: 0.05,
  });
  let m;
  if (solidParts[k].length) {
    m = new Group();
    for (const part of solidParts[k]) {
      const solid = new Mesh(part.geometry, material);
      part.matrix.decompose(solid.position, solid.quaternion, solid.scale);
      solid.name = part.name;
      m.add(solid);
    }
  } else {
    m = new Mesh(sphere, material);
    m.scale.set(...seg.radii.map((r) => Math.max(r, reach * 0.004)));
  }
  m.name = seg.name;
  scene.add(m);
  return m;
});

// How far the root segment reaches from its centre of mass along the unit vector u of its
// drawing frame: for an ellipsoid 1 / |u / r|; for solids the farthest crossing of the ray from
// the centre of mass with their surfaces, or where the ray misses them all (the centre of mass
// outside them) their farthest point along u.
const ray = new Ray();
function rootReachAlong(u) {
  if (!solidParts[0].length) {
    const r = segments[0].radii.map((v) => Math.max(v, 1e-6));
    return 1 / Math.hypot(u.x / r[0], u.y / r[1], u.z / r[2]);
  }
  ray.set(new Vector3(), u);
  const hit = new Vector3();
  const a = new Vector3();
  const b = new Vector3();
  const c = new Vector3();
  let far = -Infinity;
  for (const { geometry, matrix } of solidParts[0]) {
    const p = geometry.getAttribute('position');
    const index = geometry.getIndex();
    for (let i = 0; i < index.count; i += 3) {
      a.fromBufferAttribute(p, index.getX(i)).applyMatrix4(matrix);
      b.fromBufferAttribute(p, index.getX(i + 1)).applyMatrix4(matrix);
      c.fromBufferAttribute(p, index.getX(i + 2)).applyMatrix4(matrix);
      if (ray.intersectTriangle(a, b, c, false, hit)) far = Math.max(far, hit.length());
    }
  }
  if (far > 0) return far;
  return Math.max(0, ...solidPoints[0].map((v) => v.dot(u)));
}

// the body frame B at the centre of mass: x forward, y left, z up, each axis poking out of the
// root segment
const rootAxes = new Quaternion(S.pose[0][4], S.pose[0][5], S.pose[0][6], S.pose[0][3]);
function rootExtent(dirB) {
  // at t = 0, q_WB = 1: the root's principal axes in W are its axes in B
  return rootReachAlong(dirB.clone().applyQuaternion(rootAxes.clone().invert()));
}
const bodyAxes = new Group();
AXIS_COLOURS.forEach((colour, k) => {
  const dir = new Vector3(k === 0 ? 1 : 0, k === 1 ? 1 : 0, k === 2 ? 1 : 0);
  bodyAxes.add(makeArrow(dir, rootExtent(dir) + reach * 0.28, colour, reach * 0.007));
});
scene.add(bodyAxes);

// a marker on the chest (body +x on the root segment's surface) shows which way the trunk faces
const chest = new Mesh(new SphereGeometry(1, 24, 16),
  new MeshStandardMaterial({ color: 0xffffff, roughness: 0.4, emissive: 0x333333 }));
chest.userData.depth = rootExtent(new Vector3(1, 0, 0));
chest.scale.setScalar(Math.max(Math.min(...segments[0].radii) * 0.28, reach * 0.012));
scene.add(chest);

// the angular momentum: fixed in space, through the centre of mass
const l = new Vector3(...data.l_W);
const lNorm = l.length();
const lDir = lNorm > 0 ? l.clone().divideScalar(lNorm) : new Vector3(0, 1, 0);
const momentum = new Group();
if (lNorm > 0) {
  const length = reach * 1.45;
  momentum.add(makeArrow(lDir, length, MOMENTUM_COLOUR, reach * 0.016));
  const axis = new Line(new BufferGeometry().setFromPoints([
    lDir.clone().multiplyScalar(-length), new Vector3()]),
  new LineDashedMaterial({ color: MOMENTUM_COLOUR, dashSize: reach * 0.06, gapSize: reach * 0.05,
    transparent: true, opacity: 0.55 }));
  axis.computeLineDistances();
  momentum.add(axis);
}
scene.add(momentum);

// the path of the head direction (body +z) so far, on a sphere of the scene's size, with
// HEAD_STEPS points per sample interval (the orientation interpolated as on screen)
const HEAD_STEPS = 8;
const headPath = new Float32Array(3 * ((n - 1) * HEAD_STEPS + 1));
for (let k = 0; k < n; ++k) {
  for (let j = 0; j < (k < n - 1 ? HEAD_STEPS : 1); ++j) {
    const a = S.q[k];
    const b = S.q[Math.min(k + 1, n - 1)];
    qa.set(a[1], a[2], a[3], a[0]);
    qb.set(b[1], b[2], b[3], b[0]);
    const z = new Vector3(0, 0, reach * 1.02)
      .applyQuaternion(new Quaternion().slerpQuaternions(qa, qb, j / HEAD_STEPS));
    headPath.set([z.x, z.y, z.z], 3 * (k * HEAD_STEPS + j));
  }
}
const headGeometry = new BufferGeometry();
headGeometry.setAttribute('position', new Float32BufferAttribute(headPath, 3));
const headLine = new Line(headGeometry, new LineBasicMaterial({
  color: AXIS_COLOURS[2], transparent: true, opacity: 0.45 }));
scene.add(headLine);

// a floor grid below the body, for a sense of up and of the camera's motion
const grid = new GridHelper(reach * 8, 16, 0x5a6e96, 0x34425f);
grid.rotation.x = Math.PI / 2;
grid.position.z = -reach * 1.35;
grid.material.transparent = true;
grid.material.opacity = 0.45;
scene.add(grid);

// ----------------------------------------------------------------------------- the inset

const inset = {
  scene: new Scene(),
  camera: new PerspectiveCamera(28, 1, 0.1, 50),
  frame: $('inset'),
  size: 240,
  caption: 26,
  left: 0,
  top: 0,
};
inset.scene.add(new HemisphereLight(0xdfe7ff, 0x202838, 1.5));
{
  const light = new DirectionalLight(0xffffff, 1.4);
  light.position.set(2, -3, 4);
  inset.scene.add(light);
  inset.camera.up.set(0, 0, 1);
  const az = (-58 * Math.PI) / 180;
  const el = (22 * Math.PI) / 180;
  const d = 5.9;
  inset.camera.position.set(d * Math.cos(el) * Math.cos(az), d * Math.cos(el) * Math.sin(az),
    d * Math.sin(el));
  inset.camera.lookAt(0, 0, 0);
}
inset.scene.add(new Mesh(new SphereGeometry(1, 64, 40), new MeshStandardMaterial({
  color: 0x26365a, roughness: 0.85 })));

// graticule: the equator (the body's x-y plane) bright, other latitudes and meridians faint
function circle(points, radius, z) {
  for (let k = 0; k < 96; ++k) {
    const a = (2 * Math.PI * k) / 96;
    const b = (2 * Math.PI * (k + 1)) / 96;
    points.push(radius * Math.cos(a), radius * Math.sin(a), z, radius * Math.cos(b),
      radius * Math.sin(b), z);
  }
}
{
  const faint = [];
  for (const lat of [-60, -30, 30, 60]) {
    const phi = (lat * Math.PI) / 180;
    circle(faint, 1.003 * Math.cos(phi), 1.003 * Math.sin(phi));
  }
  for (let m = 0; m < 12; ++m) {
    const lon = (m * Math.PI) / 6;
    for (let k = 0; k < 48; ++k) {
      const a = -Math.PI / 2 + (Math.PI * k) / 48;
      const b = -Math.PI / 2 + (Math.PI * (k + 1)) / 48;
      faint.push(1.003 * Math.cos(a) * Math.cos(lon), 1.003 * Math.cos(a) * Math.sin(lon),
        1.003 * Math.sin(a), 1.003 * Math.cos(b) * Math.cos(lon),
        1.003 * Math.cos(b) * Math.sin(lon), 1.003 * Math.sin(b));
    }
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(faint, 3));
  inset.scene.add(new LineSegments(g, new LineBasicMaterial({
    color: 0x9fb3d9, transparent: true, opacity: 0.22 })));
  const eq = [];
  circle(eq, 1.004, 0);
  const e = new BufferGeometry();
  e.setAttribute('position', new Float32BufferAttribute(eq, 3));
  inset.scene.add(new LineSegments(e, new LineBasicMaterial({
    color: 0xc9d6f0, transparent: true, opacity: 0.6 })));
}
// the body axes through the sphere
AXIS_COLOURS.forEach((colour, k) => {
  const dir = new Vector3(k === 0 ? 1 : 0, k === 1 ? 1 : 0, k === 2 ? 1 : 0);
  inset.scene.add(makeArrow(dir, 2.5, colour, 0.012, dir.clone().multiplyScalar(-1.2)));
});

// L_B / l over the whole flight (faint) and so far (bright, coloured by stage)
const sphereL = S.L.map((L) => {
  const v = new Vector3(...L);
  const norm = v.length();
  return norm > 0 ? v.divideScalar(norm) : v;
});
const pathPoints = new Float32Array(3 * n);
const pathColours = new Float32Array(3 * n);
for (let k = 0; k < n; ++k) {
  pathPoints.set(sphereL[k].clone().multiplyScalar(1.012).toArray(), 3 * k);
  const c = new Color(STAGE_COLOURS[stageAt(S.t[k]) % STAGE_COLOURS.length]);
  pathColours.set([c.r, c.g, c.b], 3 * k);
}
const PATH_WIDTH = 2.6; // CSS pixels
const fullPath = new LineGeometry();
fullPath.setPositions(pathPoints);
const faint = new Line2(fullPath, new LineMaterial({
  color: 0xffffff, linewidth: 1.2, transparent: true, opacity: 0.2, depthTest: false }));
faint.renderOrder = 1;
inset.scene.add(faint);
// the path so far, one segment per sample interval, the last one ending at the current point;
// drawn twice: dim through the sphere (the far side), then bright where it is in front
const segmentEnds = new Float32Array(6 * (n - 1));
const segmentColours = new Float32Array(6 * (n - 1));
for (let k = 0; k < n - 1; ++k) {
  segmentEnds.set(pathPoints.subarray(3 * k, 3 * k + 6), 6 * k);
  segmentColours.set(pathColours.subarray(3 * k, 3 * k + 3), 6 * k);
  segmentColours.set(pathColours.subarray(3 * k, 3 * k + 3), 6 * k + 3);
}
const soFar = new LineGeometry();
soFar.setPositions(pathPoints);
soFar.setColors(pathColours);
soFar.attributes.instanceColorStart.data.array.set(segmentColours);
const behind = new Line2(soFar, new LineMaterial({
  vertexColors: true, linewidth: PATH_WIDTH, transparent: true, opacity: 0.4, depthTest: false }));
behind.renderOrder = 2;
const inFront = new Line2(soFar, new LineMaterial({ vertexColors: true, linewidth: PATH_WIDTH }));
inFront.renderOrder = 3;
for (const line of [faint, behind, inFront]) line.frustumCulled = false;
inset.scene.add(behind, inFront);
const current = new Mesh(new SphereGeometry(0.07, 20, 14),
  new MeshBasicMaterial({ color: 0xffffff, depthTest: false }));
current.renderOrder = 4;
inset.scene.add(current);
const radius = new Line(new BufferGeometry().setFromPoints([new Vector3(), new Vector3(1, 0, 0)]),
  new LineBasicMaterial({ color: MOMENTUM_COLOUR, transparent: true, opacity: 0.8, depthTest: false }));
radius.renderOrder = 4;
inset.scene.add(radius);

// ----------------------------------------------------------------------------- the labels

function makeLabel(text, colour, small = false) {
  const el = document.createElement('div');
  el.className = small ? 'label small' : 'label';
  el.textContent = text;
  el.style.color = '#' + new Color(colour).getHexString();
  document.body.appendChild(el);
  return el;
}
const labels = [];
if (lNorm > 0) {
  labels.push({ el: makeLabel('L', MOMENTUM_COLOUR), at: () => lDir.clone().multiplyScalar(reach * 1.56),
    camera, inset: false });
}
['x', 'y', 'z'].forEach((name, k) => {
  const dir = new Vector3(k === 0 ? 1 : 0, k === 1 ? 1 : 0, k === 2 ? 1 : 0);
  labels.push({ el: makeLabel(name, AXIS_COLOURS[k], true), at: () => dir.clone().multiplyScalar(1.43),
    camera: inset.camera, inset: true });
});

const projected = new Vector3();
function placeLabels(width, height) {
  for (const label of labels) {
    projected.copy(label.at()).project(label.camera);
    let x;
    let y;
    if (label.inset) {
      x = inset.left + ((projected.x + 1) / 2) * inset.size;
      y = inset.top + ((1 - projected.y) / 2) * inset.size;
    } else {
      x = ((projected.x + 1) / 2) * width;
      y = ((1 - projected.y) / 2) * height;
    }
    label.el.style.display = projected.z < 1 ? '' : 'none';
    label.el.style.left = x + 'px';
    label.el.style.top = y + 'px';
  }
}

// ----------------------------------------------------------------------------- the readouts

const fmt = (v, digits) => (Math.abs(v) < 0.5 * 10 ** -digits ? 0 : v).toFixed(digits);
$('name').textContent = data.dive || 'salto';
$('summary').textContent = `${segments.length} segments` +
  (solidCount ? ` (${solidCount} solids)` : '') + ` · |L| = ${fmt(lNorm, 1)} kg m²/s · ` +
  `flight ${fmt(duration, 3)} s`;
// the number of solids drawn, for tests and scripts
document.body.dataset.solids = String(solidCount);
if (!(lNorm > 0)) {
  inset.frame.querySelector('.legend').textContent = 'no angular momentum: L = 0';
}
$('somersaults-end').textContent = fmt(data.final.somersaults, 2);
$('twists-end').textContent = fmt(data.final.twists, 2);
$('tilt-end').textContent = `${fmt(data.final.tilt_deg, 1)}°`;
{
  const ticks = $('ticks');
  for (const iv of data.intervals.slice(1)) {
    const tick = document.createElement('i');
    tick.style.left = `${(100 * iv.start) / duration}%`;
    ticks.appendChild(tick);
  }
}

const slider = $('slider');
slider.max = String(duration);
const ICONS = {
  play: '<svg viewBox="0 0 14 14"><path d="M3 1.5v11l9.5-5.5z"/></svg>',
  pause: '<svg viewBox="0 0 14 14"><path d="M2.5 1.5h3.2v11H2.5zM8.3 1.5h3.2v11H8.3z"/></svg>',
};

// the readouts change only when their text does (no DOM work on a paused frame)
const shown = {};
function setText(id, text) {
  if (shown[id] !== text) {
    shown[id] = text;
    $(id).textContent = text;
  }
}

function showReadouts(s) {
  const t = s.t.toFixed(3);
  if (shown.time !== t) {
    shown.time = t;
    $('time').innerHTML = `t = ${t} s <span>of ${duration.toFixed(3)} s</span>`;
    slider.value = String(s.t);
  }
  setText('somersaults', fmt(s.somersault, 2));
  setText('twists', fmt(s.twist, 2));
  setText('tilt', `${fmt(s.tilt, 1)}°`);
  setText('clock', `${t} / ${duration.toFixed(2)} s`);
  const k = stageAt(s.t);
  if (shown.stage !== k) {
    shown.stage = k;
    const iv = data.intervals[k];
    const stage = $('stage');
    stage.textContent = `stage ${k + 1} of ${data.intervals.length}: `;
    const what = document.createElement('b');
    what.textContent = iv && iv.moving.length ? iv.moving.join(', ') : 'rigid';
    what.style.color = '#' + new Color(STAGE_COLOURS[k % STAGE_COLOURS.length]).getHexString();
    stage.appendChild(what);
    if (iv && iv.moving.length) stage.append(' moving');
  }
}

// ------------------------------------------------------------------------------ the frame

const offset = new Vector3();
function pose(s) {
  s.poses.forEach((p, k) => {
    meshes[k].position.copy(p.centre);
    meshes[k].quaternion.copy(p.axes);
  });
  // the body frame's origin drawn at the whole-body centre of mass, turned with q_WB
  bodyAxes.quaternion.copy(s.q_WB);
  const root = s.poses[0];
  offset.set(chest.userData.depth, 0, 0).applyQuaternion(s.q_WB);
  chest.position.copy(root.centre).add(offset);

  headGeometry.setDrawRange(0, s.i * HEAD_STEPS + Math.round(s.f * HEAD_STEPS) + 1);
  // the inset: whole segments so far, then one from the last sample to the current point
  const norm = s.L_B.length();
  const here = norm > 0 ? s.L_B.clone().divideScalar(norm) : new Vector3();
  const buffer = soFar.attributes.instanceStart.data;
  buffer.array.set(segmentEnds.subarray(0, 6 * s.i));
  buffer.array.set(pathPoints.subarray(3 * s.i, 3 * s.i + 3), 6 * s.i);
  buffer.array.set([here.x * 1.012, here.y * 1.012, here.z * 1.012], 6 * s.i + 3);
  buffer.needsUpdate = true;
  soFar.instanceCount = s.i + 1;
  current.position.copy(here).multiplyScalar(1.012);
  current.visible = norm > 0;
  radius.geometry.getAttribute('position').setXYZ(1, here.x, here.y, here.z);
  radius.geometry.getAttribute('position').needsUpdate = true;
}

function resize() {
  const w = window.innerWidth;
  const h = window.innerHeight;
  renderer.setSize(w, h, false);
  // keep the body's size in the window as it changes shape (and the user's zoom)
  const before = fitAngle();
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  const away = camera.position.clone().sub(controls.target);
  away.multiplyScalar(Math.sin(before) / Math.sin(fitAngle()));
  camera.position.copy(controls.target).add(away);
  inset.size = Math.round(Math.max(150, Math.min(270, 0.3 * Math.min(w, h))));
  inset.frame.style.width = `${inset.size}px`;
  inset.frame.style.height = `${inset.size + inset.caption + 18}px`;
}

function render() {
  const w = window.innerWidth;
  const h = window.innerHeight;
  renderer.setScissorTest(false);
  renderer.setViewport(0, 0, w, h);
  renderer.clear();
  renderer.render(scene, camera);
  // the inset in its panel (wherever the style sheet puts it), below the panel's caption
  const panel = inset.frame.getBoundingClientRect();
  inset.left = panel.left + (panel.width - inset.size) / 2;
  inset.top = panel.top + inset.caption;
  const x = inset.left;
  const y = h - inset.top - inset.size;
  renderer.setScissorTest(true);
  renderer.setViewport(x, y, inset.size, inset.size);
  renderer.setScissor(x, y, inset.size, inset.size);
  for (const line of [faint, behind, inFront]) line.material.resolution.set(inset.size, inset.size);
  renderer.clear();
  renderer.render(inset.scene, inset.camera);
  renderer.setScissorTest(false);
  placeLabels(w, h);
}

// ------------------------------------------------------------------------------ playback

const HOLD = 0.8; // s of wall time at the end of the flight before it starts again
const player = { t: 0, playing: true, speed: 0.5, held: 0 };
const speedSelect = $('speed');

function setPlaying(on) {
  player.playing = on;
  $('play').innerHTML = on ? ICONS.pause : ICONS.play;
}

function setSpeed(v) {
  player.speed = v;
  let best = speedSelect.options[0];
  for (const o of speedSelect.options) {
    if (Math.abs(Number(o.value) - v) < Math.abs(Number(best.value) - v)) best = o;
  }
  speedSelect.value = best.value;
}

function seek(t) {
  player.t = Math.min(Math.max(t, 0), duration);
  player.held = 0;
}

// #t=0.8&paused&speed=0.25&view=-60,15,1 (azimuth and elevation in degrees, zoom factor)
function applyHash() {
  const params = new URLSearchParams(window.location.hash.slice(1));
  const t = parseFloat(params.get('t'));
  if (Number.isFinite(t)) seek(t);
  if (params.has('paused')) setPlaying(false);
  if (params.has('play')) setPlaying(true);
  const speed = parseFloat(params.get('speed'));
  if (Number.isFinite(speed) && speed > 0) setSpeed(speed);
  const view = (params.get('view') || '').split(',').map(parseFloat);
  if (view.length >= 2 && view.slice(0, 2).every(Number.isFinite)) {
    setView(view[0], view[1], Number.isFinite(view[2]) && view[2] > 0 ? view[2] : 1);
  }
}

$('play').addEventListener('click', () => {
  if (!player.playing && player.t >= duration) seek(0);
  setPlaying(!player.playing);
});
speedSelect.addEventListener('change', () => setSpeed(Number(speedSelect.value)));
slider.addEventListener('input', () => {
  setPlaying(false);
  seek(Number(slider.value));
});
window.addEventListener('keydown', (e) => {
  if (e.target instanceof HTMLSelectElement) return;
  const step = S.t[1] - S.t[0];
  if (e.code === 'Space' && !(e.target instanceof HTMLButtonElement)) {
    e.preventDefault();
    $('play').click();
  } else if (e.code === 'ArrowRight' || e.code === 'ArrowLeft') {
    e.preventDefault();
    setPlaying(false);
    seek(player.t + (e.code === 'ArrowRight' ? step : -step));
  } else if (e.code === 'Home') {
    seek(0);
  } else if (e.code === 'End') {
    seek(duration);
  }
});
window.addEventListener('resize', resize);
window.addEventListener('hashchange', applyHash);

setPlaying(true);
setSpeed(0.5);
resize();
setView(-62, 14);
applyHash();

let last = performance.now();
let frames = 0;
function frame(now) {
  const dt = Math.min((now - last) / 1000, 0.1);
  last = now;
  if (player.playing) {
    if (player.t >= duration) {
      player.held += dt;
      if (player.held > HOLD) seek(0);
    } else {
      player.t = Math.min(player.t + dt * player.speed, duration);
    }
  }
  const s = stateAt(player.t);
  pose(s);
  showReadouts(s);
  controls.update();
  render();
  if (++frames === 1) {
    const status = $('status');
    if (status.dataset.state !== 'error') {
      status.dataset.state = 'ready';
      status.textContent = `ready: ${segments.length} segments, ${n} samples`;
    }
  }
  // the time of the last frame drawn, for tests and scripts
  document.body.dataset.t = s.t.toFixed(6);
  document.body.dataset.playing = String(player.playing);
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
