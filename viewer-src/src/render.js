// The WebGL side: one three.js scene per panel (the prediction, and the FE solve when there is one), an orbit
// camera shared by both, the rest shape as a ghost, colour by |u| with the colour bar's map.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

// viridis, 9 stops (matplotlib's), for |u| from 0 to the scale's top.
const VIRIDIS = [
  [0.267, 0.005, 0.329], [0.279, 0.175, 0.483], [0.230, 0.322, 0.546], [0.173, 0.449, 0.558],
  [0.128, 0.567, 0.551], [0.153, 0.683, 0.503], [0.369, 0.789, 0.383], [0.678, 0.864, 0.190],
  [0.993, 0.906, 0.144],
];

export function colourOf(t, out, o) {
  const s = Math.min(1, Math.max(0, t)) * (VIRIDIS.length - 1);
  const i = Math.min(VIRIDIS.length - 2, Math.floor(s));
  const f = s - i;
  const a = VIRIDIS[i];
  const b = VIRIDIS[i + 1];
  out[o] = a[0] + f * (b[0] - a[0]);
  out[o + 1] = a[1] + f * (b[1] - a[1]);
  out[o + 2] = a[2] + f * (b[2] - a[2]);
}

// One small shader pair for the surfaces: a head-light's diffuse term per vertex and a pass-through fragment
// shader, so a frame costs little even where WebGL is drawn on the CPU (SwiftShader): three's lit materials
// shade every pixel. Colours are sRGB, written as they are (the colour bar shows the same stops).
const VERTEX = `
attribute vec3 tint;
uniform vec3 base;
uniform float useTint;
varying vec3 vColour;
void main() {
  vec4 mv = modelViewMatrix * vec4(position, 1.0);
  float d = abs(dot(normalize(normalMatrix * normal), normalize(-mv.xyz)));
  vec3 c = mix(base, tint, useTint);
  vColour = c * (0.32 + 0.68 * d) + vec3(0.10) * pow(d, 16.0);
  gl_Position = projectionMatrix * mv;
}`;
const FRAGMENT = `
uniform float opacity;
varying vec3 vColour;
void main() { gl_FragColor = vec4(vColour, opacity); }`;

function surfaceMaterial({ colour = 0x888888, tint = true, opacity = 1 } = {}) {
  return new THREE.ShaderMaterial({
    uniforms: { base: { value: new THREE.Color(colour) }, useTint: { value: tint ? 1 : 0 }, opacity: { value: opacity } },
    vertexShader: VERTEX,
    fragmentShader: FRAGMENT,
    // front faces only: the surfaces are closed and outward (right-hand triangles), so the back faces are
    // hidden anyway, and skipping them halves SwiftShader's work (a double-sided ghost costs two passes)
    side: THREE.FrontSide,
    transparent: opacity < 1,
    depthWrite: opacity >= 1,
  });
}

export function cssGradient() {
  const stops = VIRIDIS.map((c, i) => `rgb(${c.map((v) => Math.round(255 * v)).join(',')}) ${(100 * i) / (VIRIDIS.length - 1)}%`);
  return `linear-gradient(to top, ${stops.join(', ')})`;
}

function surfaceGeometry(nPoints, faces) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * nPoints), 3));
  g.setAttribute('tint', new THREE.BufferAttribute(new Float32Array(3 * nPoints), 3));
  g.setAttribute('normal', new THREE.BufferAttribute(new Float32Array(3 * nPoints), 3));
  g.setIndex(new THREE.BufferAttribute(faces, 1));
  return g;
}

/** Is WebGL drawn on the CPU here (SwiftShader, llvmpipe)? Asked of a throw-away context. */
function softwareWebGL() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return false;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  const lose = gl.getExtension('WEBGL_lose_context');
  if (lose) lose.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}

class Panel {
  constructor(nPoints, faces, rest, label) {
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f5f7);
    this.geometry = surfaceGeometry(nPoints, faces);
    this.mesh = new THREE.Mesh(this.geometry, surfaceMaterial());
    this.scene.add(this.mesh);
    const ghostGeometry = new THREE.BufferGeometry();
    ghostGeometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(rest), 3));
    ghostGeometry.setIndex(new THREE.BufferAttribute(faces, 1));
    ghostGeometry.computeVertexNormals();
    ghostGeometry.setAttribute('tint', new THREE.BufferAttribute(new Float32Array(3 * nPoints), 3));
    this.ghost = new THREE.Mesh(ghostGeometry, surfaceMaterial({ colour: 0x6f7a8e, tint: false, opacity: 0.22 }));
    // (no outline lines: SwiftShader draws lines slowly, they cost more than the ghost surface itself)
    this.scene.add(this.ghost);
    this.label = label;
  }

  /** positions (3n, float64 mm) and colour values t (n, 0..1) into the GPU buffers. */
  update(positions, t) {
    const pos = this.geometry.attributes.position.array;
    const col = this.geometry.attributes.tint.array;
    for (let i = 0; i < positions.length; i++) pos[i] = positions[i];
    for (let i = 0; i < t.length; i++) colourOf(t[i], col, 3 * i);
    this.geometry.attributes.position.needsUpdate = true;
    this.geometry.attributes.tint.needsUpdate = true;
    this.geometry.computeVertexNormals();
    this.geometry.computeBoundingSphere();
  }

  setGhost(visible) {
    this.ghost.visible = visible;
  }

  /** The palate (points 3m float64, faces Uint32Array): a pale surface, drawn from both sides, its faces
   * in the footprint (setFootprint) red. Flat-shaded: each face its own three vertices. */
  addPalate(points, faces) {
    const f = faces.length / 3;
    const pos = new Float32Array(9 * f);
    for (let k = 0; k < 3 * f; k++) for (let i = 0; i < 3; i++) pos[3 * k + i] = points[3 * faces[k] + i];
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    g.setAttribute('tint', new THREE.BufferAttribute(new Float32Array(9 * f), 3));
    g.computeVertexNormals();
    const m = surfaceMaterial({ colour: 0xe8dcc4, tint: true, opacity: 0.85 });
    m.side = THREE.DoubleSide;
    this.palate = new THREE.Mesh(g, m);
    this.scene.add(this.palate);
    this.setFootprint(new Uint8Array(f));
  }

  /** touched (f, 0/1) -> the palate's face colours: red where touched, bone-white elsewhere. */
  setFootprint(touched) {
    if (!this.palate) return;
    const col = this.palate.geometry.attributes.tint.array;
    for (let k = 0; k < touched.length; k++) {
      const c = touched[k] ? [0.85, 0.1, 0.1] : [0.91, 0.86, 0.77];
      for (let v = 0; v < 3; v++) for (let i = 0; i < 3; i++) col[9 * k + 3 * v + i] = c[i];
    }
    this.palate.geometry.attributes.tint.needsUpdate = true;
  }

  setPalate(visible) {
    if (this.palate) this.palate.visible = visible;
  }
}

export class Renderer {
  /** container: the element to fill; rest (3n float64); faces (Uint32Array 3f). Throws without WebGL. */
  constructor(container, nPoints, faces, rest) {
    this.container = container;
    // A software rasteriser (SwiftShader, on machines without a GPU) pays for every sample: no MSAA there.
    const q = new URLSearchParams(location.search);
    this.software = softwareWebGL();
    const antialias = q.has('aa') ? q.get('aa') === '1' : !this.software;
    this.renderer = new THREE.WebGLRenderer({ antialias });
    this.renderer.setPixelRatio(q.has('scale') ? Number(q.get('scale')) : this.software ? 1 : window.devicePixelRatio || 1);
    this.antialias = antialias;
    container.appendChild(this.renderer.domElement);
    this.panels = [new Panel(nPoints, faces, rest, 'prediction')];
    this.second = new Panel(nPoints, faces, rest, 'FE solve');
    this.split = false;
    // centre and size of the rest shape: the camera orbits its centre
    const box = new THREE.Box3().setFromBufferAttribute(this.panels[0].ghost.geometry.attributes.position);
    this.centre = box.getCenter(new THREE.Vector3());
    this.radius = box.getSize(new THREE.Vector3()).length() / 2;
    this.camera = new THREE.PerspectiveCamera(30, 1, this.radius / 50, this.radius * 50);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(this.centre);
    this.controls.addEventListener('change', () => this.requestRender());
    this.pending = false;
    this.view('sagittal');
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  /** Standard views in the mesh frame of docs/design/frame-and-units.md §2 (x left-right, y anterior +, z superior +). */
  view(name) {
    // the bounding sphere (half the box diagonal, which overstates the tongue) fits the 30° field of view;
    // a panel narrower than 0.9 of its height zooms out in render()
    const d = this.radius * 3.4;
    const c = this.centre;
    const dirs = {
      sagittal: [[1, 0, 0], [0, 0, 1]], // from the right (+x)
      coronal: [[0, 1, 0], [0, 0, 1]], // from the front (+y)
      axial: [[0, 0, 1], [0, 1, 0]], // from the top (+z), anterior up
      oblique: [[0.8, 0.9, 0.6], [0, 0, 1]],
    };
    const [dir, up] = dirs[name] || dirs.sagittal;
    const v = new THREE.Vector3(...dir).normalize();
    this.camera.up.set(...up);
    this.camera.position.set(c.x + d * v.x, c.y + d * v.y, c.z + d * v.z);
    this.controls.target.copy(c);
    this.camera.lookAt(c);
    this.controls.update();
    this.requestRender();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.requestRender();
  }

  setSplit(on) {
    this.split = on;
    this.panels = on ? [this.panels[0], this.second] : [this.panels[0]];
    this.requestRender();
  }

  setGhost(visible) {
    this.panels[0].setGhost(visible);
    this.second.setGhost(visible);
    this.requestRender();
  }

  /** Show the palate in both panels (points 3m float64, faces Uint32Array 3f). */
  addPalate(points, faces) {
    this.panels[0].addPalate(points, faces);
    this.second.addPalate(points, faces);
    this.requestRender();
  }

  setPalate(visible) {
    this.panels[0].setPalate(visible);
    this.second.setPalate(visible);
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.render();
    });
  }

  /** Draw now (both panels side by side when split). */
  render() {
    const r = this.renderer;
    const size = r.getSize(new THREE.Vector2());
    const n = this.panels.length;
    const w = Math.floor(size.x / n);
    r.setScissorTest(n > 1);
    this.camera.aspect = w / Math.max(1, size.y);
    this.camera.zoom = Math.min(1, this.camera.aspect / 0.9);
    this.camera.updateProjectionMatrix();
    this.panels.forEach((p, i) => {
      r.setViewport(i * w, 0, w, size.y);
      r.setScissor(i * w, 0, w, size.y);
      r.render(p.scene, this.camera);
    });
  }

  /** Wait until the frame is drawn (for timing): reading a pixel back cannot return before it is. */
  finish() {
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.pixel || (this.pixel = new Uint8Array(4)));
  }
}
