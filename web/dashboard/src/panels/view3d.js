// The 3D view, from the roles entities and signals declare (docs/protocol.md, "Roles"): the robot
// of the first entity with the role robot_model, from its URDF (the command its urdf_command
// property names), moving with the q its configuration input is fed; every signal with the role
// pose as a frame, com as the CoM with its ground projection, target as a fainter frame or a
// point. It redraws only when a value or the camera changed.

import * as THREE from 'three';
import {OrbitControls} from 'three/addons/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';
import {el, errorText} from './dom.js';
import {fromHomogeneous, robotPose} from '../lib/pose.js';
import {drawable} from '../lib/view_model.js';

const RATE_HZ = 30;
const BACKGROUND = 0xf4f6f8;

export function createView3dPanel(root, ctx) {
  const host = el('div', {class: 'view3d-canvas'});
  const overlay = el('div', {class: 'overlay', text: '3D view: waiting for the graph'});
  root.append(host, overlay);
  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  host.append(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
  camera.up.set(0, 0, 1);
  camera.position.set(2.4, -2.0, 1.5);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0, 0.7);
  controls.update();
  addStage(scene);
  const marks = new Marks(scene);
  let robot = null;
  let urdfText = null;
  let jointNames = [];
  let subscription = null;
  let due = true;
  let source = null;
  let frames = 0;

  const invalidate = () => {
    due = true;
  };
  controls.addEventListener('change', invalidate);

  function resize() {
    const w = Math.max(50, host.clientWidth);
    const h = Math.max(50, host.clientHeight);
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = `${w}px`;
    renderer.domElement.style.height = `${h}px`;
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    invalidate();
  }
  new ResizeObserver(resize).observe(host);

  function frame() {
    if (due) {
      due = false;
      renderer.render(scene, camera);
      frames++;
    }
    requestAnimationFrame(frame);
  }

  let loads = 0;
  async function load() {
    const run = ++loads;
    if (subscription) subscription.close();
    subscription = null;
    const model = ctx.catalog.withRole('robot_model')[0];
    const {urdf_command: urdfCommand, joint_names_command: namesCommand} = (model && model.properties) || {};
    if (!model || !urdfCommand || !namesCommand) {
      setRobot(null);
      urdfText = null;
      marks.clear();
      overlay.textContent = model ? `3D view: ${model.name} names no urdf_command and joint_names_command`
                                  : '3D view: the graph has no robot model (an entity with the role robot_model)';
      return;
    }
    try {
      // Both commands are read-only: no token needed where reads need none.
      const [urdf, names] = await ctx.client.batch([
        {method: 'command.call', params: {entity: model.name, command: urdfCommand}},
        {method: 'command.call', params: {entity: model.name, command: namesCommand}},
      ]);
      if (urdf.error) throw urdf.error;
      if (names.error) throw names.error;
      if (run !== loads) return;
      // The graph changes more often than the robot: keep the model while its URDF is the same.
      if (!robot || urdf.result.result !== urdfText) setRobot(parseRobot(urdf.result.result, ctx.log));
      urdfText = urdf.result.result;
      jointNames = names.result.result;
    } catch (error) {
      overlay.textContent = `3D view: ${errorText(error)}`;
      return;
    }
    const q = model.signals.find((s) => s.direction === 'in' && (s.roles || []).includes('configuration'));
    if (!q) {
      overlay.textContent = `3D view: ${model.name} has no input with the role configuration`;
      return;
    }
    source = q.source || `${model.name}.${q.name}`;
    const paths = marks.configure(ctx.catalog);
    subscription = ctx.client.subscribe([source, ...paths], RATE_HZ, onUpdate);
    overlay.textContent = `${model.name}: q from ${source}; ${marks.count()} frames, points and targets`;
  }

  function setRobot(next) {
    if (robot) {
      scene.remove(robot);
      dispose(robot);
    }
    robot = next;
    if (robot) scene.add(robot);
    invalidate();
  }

  function onUpdate(u) {
    const q = u.values[source];
    if (robot && Array.isArray(q)) {
      try {
        const pose = robotPose(q, jointNames);
        robot.position.set(...pose.position);
        robot.quaternion.set(pose.quaternion.x, pose.quaternion.y, pose.quaternion.z, pose.quaternion.w);
        for (const [name, value] of Object.entries(pose.joints)) robot.setJointValue(name, value);
      } catch (error) {
        overlay.textContent = `3D view: ${error.message}`;
      }
    }
    marks.update(u.values);
    root.dataset.tick = String(u.tick);
    invalidate();
  }

  // For tests: renders now and tells how much of the picture is not background.
  function snapshot() {
    renderer.render(scene, camera);
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const pixels = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    const bg = new THREE.Color(BACKGROUND);
    const [br, bgc, bb] = [bg.r, bg.g, bg.b].map((c) => Math.round(c * 255));
    let other = 0;
    let hash = 0;
    for (let i = 0; i < pixels.length; i += 4) {
      if (Math.abs(pixels[i] - br) + Math.abs(pixels[i + 1] - bgc) + Math.abs(pixels[i + 2] - bb) > 24) other++;
      hash = (hash * 31 + pixels[i] + 7 * pixels[i + 1] + 13 * pixels[i + 2]) >>> 0;
    }
    return {width: w, height: h, nonBackground: other / (w * h), hash, frames};
  }

  ctx.catalog.addEventListener('change', () => load());
  resize();
  requestAnimationFrame(frame);
  return {snapshot, get robot() { return robot; }, camera, controls};
}

function parseRobot(text, log) {
  const loader = new URDFLoader();
  loader.loadMeshCb = (path, manager, done) => {
    log.add('info', `3D view: mesh ${path} is not served; a small box stands for it`);
    done(new THREE.Mesh(new THREE.BoxGeometry(0.04, 0.04, 0.04), new THREE.MeshStandardMaterial({color: 0x999999})));
  };
  const robot = loader.parse(text);
  for (const joint of Object.values(robot.joints)) joint.ignoreLimits = true;
  robot.traverse((o) => {
    if (o.isMesh && o.material && o.material.isMeshPhongMaterial) o.material.shininess = 10;
  });
  return robot;
}

// Frees the GPU buffers of an object tree that leaves the scene.
function dispose(root) {
  root.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    const materials = Array.isArray(o.material) ? o.material : o.material ? [o.material] : [];
    for (const m of materials) m.dispose();
  });
}

function addStage(scene) {
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 2.0);
  sun.position.set(3, -2, 5);
  scene.add(sun);
  const grid = new THREE.GridHelper(4, 16, 0x9aa4ae, 0xd0d5db);
  grid.rotation.x = Math.PI / 2;
  scene.add(grid);
  scene.add(new THREE.AxesHelper(0.3));
}

// What the signals' roles ask to draw: poses (4x4) as frames, the CoM (3) with its ground
// projection, and targets, homogeneous as fainter frames, 3-vectors as points.
class Marks {
  constructor(scene) {
    this.scene = scene;
    this.items = new Map();
  }

  count() {
    return this.items.size;
  }

  clear() {
    for (const item of this.items.values()) {
      this.scene.remove(item.object);
      dispose(item.object);
    }
    this.items.clear();
  }

  configure(catalog) {
    this.clear();
    for (const s of drawable(catalog.signals())) {
      if (s.kind === 'pose') this.add(s.path, 'frame', axes(0.12, 1));
      if (s.kind === 'com') this.add(s.path, 'com', comMarker());
      if (s.kind === 'target-frame') this.add(s.path, 'frame', axes(0.08, 0.45));
      if (s.kind === 'target-point') this.add(s.path, 'point', sphere(0.02, 0x1a7f37));
    }
    return [...this.items.keys()];
  }

  add(path, kind, object) {
    object.visible = false;
    this.scene.add(object);
    this.items.set(path, {kind, object});
  }

  update(values) {
    for (const [path, item] of this.items) {
      const v = values[path];
      item.object.visible = place(item, v);
    }
  }
}

function place(item, v) {
  if (item.kind === 'frame') {
    if (!Array.isArray(v) || v.length !== 4) return false;
    const p = fromHomogeneous(v);
    item.object.position.set(...p.position);
    item.object.quaternion.set(p.quaternion.x, p.quaternion.y, p.quaternion.z, p.quaternion.w);
    return true;
  }
  if (!Array.isArray(v) || v.length !== 3) return false;
  if (item.kind === 'com') {
    item.object.position.set(v[0], v[1], 0);
    item.object.children[0].position.set(0, 0, v[2]);
    item.object.children[2].scale.set(1, 1, Math.max(1e-3, v[2]));
    return true;
  }
  item.object.position.set(...v);
  return true;
}

function axes(length, opacity) {
  const group = new THREE.Group();
  const colours = [0xd62728, 0x2ca02c, 0x1f77b4];
  const dirs = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  dirs.forEach((d, i) => {
    const geometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(...d).multiplyScalar(length)]);
    const material = new THREE.LineBasicMaterial({color: colours[i], transparent: opacity < 1, opacity, depthTest: false});
    const line = new THREE.Line(geometry, material);
    line.renderOrder = 2;
    group.add(line);
  });
  return group;
}

function sphere(radius, colour) {
  const m = new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 12), new THREE.MeshBasicMaterial({color: colour, depthTest: false, transparent: true, opacity: 0.8}));
  m.renderOrder = 3;
  return m;
}

// The CoM: a sphere at its height, a disc on the ground below it and a line joining them.
function comMarker() {
  const group = new THREE.Group();
  group.add(sphere(0.03, 0xcf222e));
  const disc = new THREE.Mesh(new THREE.CircleGeometry(0.04, 24), new THREE.MeshBasicMaterial({color: 0xcf222e, transparent: true, opacity: 0.6, side: THREE.DoubleSide}));
  disc.position.z = 0.001;
  group.add(disc);
  const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(0, 0, 1)]),
      new THREE.LineDashedMaterial({color: 0xcf222e, dashSize: 0.02, gapSize: 0.015}));
  line.computeLineDistances();
  group.add(line);
  return group;
}
