// The replay page of rover_sim --replay-html (docs/viewer.md): the run's glTF scene played with three.js,
// a timeline, and a plot of pitch, roll and stability margin against time.
//
// The page holds two data elements the C++ writer fills: #mobmanip-run (JSON: the series, the start view,
// the rover's body names) and #mobmanip-glb (the .glb in base64). Query parameters (all optional):
//   t=SECONDS paused=1            start at that time, not playing
//   eye=x,y,z target=x,y,z fov=deg  the camera, in simulator coordinates (z up, m), vertical fov
//   silhouette=1                  only the rover, flat white on black
//   size=WxH                      the 3D view's size in CSS pixels (default: the window's width)

import * as THREE from 'three';
import {GLTFLoader} from 'three/examples/jsm/loaders/GLTFLoader.js';
import {OrbitControls} from 'three/examples/jsm/controls/OrbitControls.js';

import {drawPlot, plotTimeAt} from './plot.js';
import {parseOptions, toThree} from './options.js';
import {buildPage} from './page.js';

function decodeBase64(text) {
  const bytes = atob(text.trim());
  const out = new Uint8Array(bytes.length);
  for (let i = 0; i < bytes.length; ++i) out[i] = bytes.charCodeAt(i);
  return out.buffer;
}

function readRun() {
  const run = JSON.parse(document.getElementById('mobmanip-run').textContent);
  const glb = decodeBase64(document.getElementById('mobmanip-glb').textContent);
  return {run, glb};
}

function addLights(scene, run) {
  scene.add(new THREE.HemisphereLight(0xdce6f0, 0x6b6358, 1.2));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  const d = toThree(run.sun_direction || [-0.4, -0.3, -1.0]);
  sun.position.set(-d[0], -d[1], -d[2]).normalize().multiplyScalar(50);
  scene.add(sun);
}

// the renderer's 1 m grid on the ground plane z = 0, 200 m across, faded by the fog
function groundGrid() {
  // in 2 m pieces: a line through the camera's plane is lost whole by some software rasterisers
  const half = 100, piece = 2, points = [];
  for (let k = -half; k <= half; ++k)
    for (let a = -half; a < half; a += piece) {
      points.push(k, 0, a, k, 0, a + piece);  // three.js coordinates: y up, the plane y = 0
      points.push(a, 0, k, a + piece, 0, k);
    }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
  const colour = new THREE.Color().setRGB(0.45, 0.44, 0.41, THREE.SRGBColorSpace);
  const grid = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({color: colour}));
  grid.position.y = 0.002;
  return grid;
}

// silhouette=1: the rover's meshes flat white, everything else hidden, on black
function applySilhouette(scene, root, run) {
  scene.background = new THREE.Color(0x000000);
  scene.fog = null;
  const white = new THREE.MeshBasicMaterial({color: 0xffffff});
  const rover = new Set((run.rover_bodies || []).map((n) => THREE.PropertyBinding.sanitizeNodeName(n)));
  const shown = new Set();
  root.traverse((o) => {
    if (rover.has(o.name)) o.traverse((c) => shown.add(c));
  });
  root.traverse((o) => {
    if (o.isMesh) {
      o.visible = shown.has(o);
      o.material = white;
    }
  });
}

function setCamera(camera, controls, view) {
  camera.fov = view.fov;
  camera.position.fromArray(toThree(view.eye));
  controls.target.fromArray(toThree(view.target));
  camera.updateProjectionMatrix();
  controls.update();
}

class Player {
  constructor(page, run, gltf, options) {
    this.page = page;
    this.run = run;
    this.options = options;
    this.scene = new THREE.Scene();
    // the renderer's sky at the horizon and its haze (half at 100 m) as fog; the ground quad stretched far
    // beyond the fog so that its edge is never seen
    this.scene.background = new THREE.Color().setRGB(0.78, 0.85, 0.93, THREE.SRGBColorSpace);
    this.scene.fog = new THREE.Fog(this.scene.background, 0, 200);
    const ground = gltf.scene.getObjectByName('ground');
    if (ground) {
      ground.scale.set(10, 10, 1);
      ground.traverse((o) => {  // pushed back in depth, so that the grid drawn on it is not lost in it
        if (!o.isMesh) return;
        o.material = o.material.clone();
        o.material.polygonOffset = true;
        o.material.polygonOffsetFactor = 2;
        o.material.polygonOffsetUnits = 2;
      });
    }
    this.scene.add(gltf.scene);
    if (ground && !options.silhouette) this.scene.add(groundGrid());
    addLights(this.scene, run);
    if (options.silhouette) applySilhouette(this.scene, gltf.scene, run);
    this.mixer = new THREE.AnimationMixer(gltf.scene);
    this.clip = gltf.animations[0] || null;
    if (this.clip) this.mixer.clipAction(this.clip).play();
    const times = run.time || [];
    this.duration = this.clip ? this.clip.duration : times.length ? times[times.length - 1] : 0;
    this.time = Math.min(Math.max(options.t, 0), this.duration);
    this.playing = !options.paused;
    this.speed = 1;
    this.dirty = true;
    this.renderer = new THREE.WebGLRenderer({canvas: page.view, antialias: !options.silhouette,
                                             preserveDrawingBuffer: true});
    this.renderer.setPixelRatio(options.size ? 1 : window.devicePixelRatio || 1);
    this.camera = new THREE.PerspectiveCamera(50, 4 / 3, 0.05, 400);
    this.controls = new OrbitControls(this.camera, page.view);
    setCamera(this.camera, this.controls, options.view || run.start_view);
    this.resize();
    this.wire();
  }

  resize() {
    const page = this.page;
    const w = this.options.size ? this.options.size[0] : page.viewBox.clientWidth;
    const h = this.options.size ? this.options.size[1] : Math.max(240, Math.round(window.innerHeight * 0.6));
    this.renderer.setSize(w, h, true);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    page.plot.width = Math.max(200, page.plotBox.clientWidth) * (window.devicePixelRatio || 1);
    page.plot.height = 170 * (window.devicePixelRatio || 1);
    this.plotBase = null;  // redrawn at the next frame
  }

  wire() {
    const page = this.page;
    const changed = () => {
      this.dirty = true;
    };
    page.play.addEventListener('click', () => {
      if (!this.playing && this.time >= this.duration) this.time = 0;
      this.playing = !this.playing;
      changed();
    });
    page.scrub.max = String(this.duration);
    page.scrub.addEventListener('input', () => {
      this.time = Number(page.scrub.value);
      changed();
    });
    page.speed.addEventListener('change', () => {
      this.speed = Number(page.speed.value);
    });
    page.plot.addEventListener('click', (e) => {
      const r = page.plot.getBoundingClientRect();
      const t = plotTimeAt(this.run, this.duration, (e.clientX - r.left) / r.width);
      if (t !== null) this.time = t;
      changed();
    });
    this.controls.addEventListener('change', changed);
    window.addEventListener('resize', () => {
      this.resize();
      changed();
    });
  }

  advance(dt) {
    if (!this.playing) return;
    this.time += dt * this.speed;
    if (this.time > this.duration) this.time = this.duration > 0 ? this.time % this.duration : 0;
  }

  // draws when playing or when something changed (paused, the page costs nothing)
  draw() {
    if (!this.playing && !this.dirty) return;
    this.dirty = false;
    // LoopRepeat wraps at the clip's end: keep just inside it so that the last key shows
    this.mixer.setTime(Math.min(this.time, Math.max(0, this.duration - 1e-6)));
    this.renderer.render(this.scene, this.camera);
    const page = this.page;
    page.play.textContent = this.playing ? 'pause' : 'play';
    if (document.activeElement !== page.scrub) page.scrub.value = String(this.time);
    page.clock.textContent = `${this.time.toFixed(2)} / ${this.duration.toFixed(2)} s`;
    this.plotBase = drawPlot(page.plot, this.run, this.duration, this.time, this.plotBase);
  }
}

function fail(message) {
  console.error(`mobmanip replay: ${message}`);
  const p = document.createElement('p');
  p.className = 'mobmanip-error';
  p.textContent = message;
  document.body.appendChild(p);
}

function start() {
  const options = parseOptions(window.location.search);
  if (options.errors.length) {
    fail(options.errors.join('; '));
    return;
  }
  // ms since the page's navigation began, for measuring the load (docs/viewer.md)
  const timings = {script: performance.now()};
  window.replayTimings = timings;
  const {run, glb} = readRun();
  timings.decoded = performance.now();
  const page = buildPage(run, options);
  new GLTFLoader().parse(glb, '', (gltf) => {
    timings.parsed = performance.now();
    const player = new Player(page, run, gltf, options);
    let last = performance.now();
    const start = player.time;
    const tick = (now) => {
      player.advance(Math.min(0.1, Math.max(0, (now - last) / 1000)));
      last = now;
      player.draw();
      window.replayTime = player.time;
      if (!timings.playing && player.time !== start) timings.playing = performance.now();  // the first step
      requestAnimationFrame(tick);
    };
    player.draw();
    timings.drawn = performance.now();
    window.replayPlayer = player;
    window.replayReady = true;
    window.replayTime = player.time;
    requestAnimationFrame(tick);
  }, (error) => fail(`cannot read the replay: ${error && error.message ? error.message : error}`));
}

start();
