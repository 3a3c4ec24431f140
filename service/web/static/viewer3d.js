// The 3D view of a job: its mesh (vertex colours, or coloured by error against the GT mesh), the input
// cameras as frusta and the prior points. World frame of the API: metres, OpenCV camera axes.
import {
  AmbientLight,
  Box3,
  BufferGeometry,
  Color,
  DirectionalLight,
  FrontSide,
  Float32BufferAttribute,
  HemisphereLight,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshStandardMaterial,
  OrbitControls,
  PerspectiveCamera,
  PLYLoader,
  Points,
  PointsMaterial,
  Scene,
  Sphere,
  Vector3,
  WebGLRenderer,
} from "./vendor/three.bundle.js";

// the error ramp of sparis.pipeline.viewer.ERROR_RAMP: green 0, yellow half the scale, red the scale
export const RAMP = [
  [26, 152, 80],
  [254, 224, 139],
  [215, 48, 39],
];

export function rampColour(t) {
  const x = Math.min(Math.max(t, 0), 1) * 2;
  const i = Math.min(Math.floor(x), 1),
    f = x - i;
  return RAMP[i].map((c, k) => (c * (1 - f) + RAMP[i + 1][k] * f) / 255);
}

// certainty 0..1 -> a blue-to-yellow ramp (viridis's ends)
export function certaintyColour(t) {
  const a = [68, 1, 84],
    b = [33, 145, 140],
    c = [253, 231, 37];
  const x = Math.min(Math.max(t, 0), 1) * 2;
  const [p, q, f] = x < 1 ? [a, b, x] : [b, c, x - 1];
  return p.map((v, k) => (v * (1 - f) + q[k] * f) / 255);
}

export class SceneView {
  constructor(container) {
    this.container = container;
    this.scene = new Scene();
    this.scene.background = new Color(0xf4f5f7);
    this.camera = new PerspectiveCamera(50, 1, 0.01, 1000);
    // preserveDrawingBuffer: a screenshot (and the tests) can read what was drawn
    // a logarithmic depth buffer: a wall's two sides, centimetres apart, must not fight at room scale
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true, logarithmicDepthBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    container.append(this.renderer.domElement);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.render());
    this.scene.add(new HemisphereLight(0xffffff, 0x667788, 2.0));
    this.scene.add(new AmbientLight(0xffffff, 0.6));
    const sun = new DirectionalLight(0xffffff, 1.2);
    sun.position.set(1, 2, 3);
    this.camera.add(sun);
    this.scene.add(this.camera);
    this.layers = { mesh: null, error: null, cameras: null, points: null };
    this.observer = new ResizeObserver(() => this.resize());
    this.observer.observe(container);
    this.resize();
  }

  resize() {
    const w = this.container.clientWidth || 640,
      h = this.container.clientHeight || 420;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  dispose() {
    this.observer.disconnect();
    this.controls.dispose();
    this.renderer.dispose();
  }

  set(name, object) {
    if (this.layers[name]) this.scene.remove(this.layers[name]);
    this.layers[name] = object;
    if (object) this.scene.add(object);
  }

  show(name, visible) {
    if (this.layers[name]) this.layers[name].visible = visible;
    this.render();
  }

  // a PLY (ArrayBuffer) as the mesh layer ("mesh" or "error")
  addMesh(name, buffer) {
    const geometry = new PLYLoader().parse(buffer);
    geometry.computeVertexNormals();
    const coloured = !!geometry.getAttribute("color"); // PLYLoader turns PLY's sRGB into linear
    const material = new MeshStandardMaterial({
      vertexColors: coloured,
      color: coloured ? 0xffffff : 0xb8c4d6,
      side: FrontSide, // a room seen from outside: its near walls face away and drop out (a dollhouse view)
      roughness: 0.85,
      metalness: 0,
    });
    this.set(name, new Mesh(geometry, material));
    return geometry.getAttribute("position").count;
  }

  // cameras.json -> one frustum per view (selected ones in orange); sets the up direction
  addCameras(cams) {
    const box = this.bounds() || new Box3().setFromPoints(cams.views.map((v) => centre(v.c2w)));
    const size = box.getSize(new Vector3()).length() || 1;
    const depth = 0.06 * size;
    const pos = [],
      col = [];
    const up = new Vector3();
    for (const v of cams.views) {
      const m = v.c2w,
        K = v.K;
      const c = centre(m);
      up.add(new Vector3(-m[0][1], -m[1][1], -m[2][1])); // OpenCV +y is down
      const corners = [
        [0, 0],
        [cams.width, 0],
        [cams.width, cams.height],
        [0, cams.height],
      ].map(([u, w]) => {
        const x = ((u - K[0][2]) / K[0][0]) * depth,
          y = ((w - K[1][2]) / K[1][1]) * depth;
        return new Vector3(
          m[0][0] * x + m[0][1] * y + m[0][2] * depth + m[0][3],
          m[1][0] * x + m[1][1] * y + m[1][2] * depth + m[1][3],
          m[2][0] * x + m[2][1] * y + m[2][2] * depth + m[2][3],
        );
      });
      const colour = v.selected ? [0.85, 0.45, 0.1] : [0.55, 0.55, 0.6];
      const segment = (a, b) => {
        pos.push(a.x, a.y, a.z, b.x, b.y, b.z);
        col.push(...colour, ...colour);
      };
      corners.forEach((p, i) => {
        segment(c, p);
        segment(p, corners[(i + 1) % 4]);
      });
      segment(corners[0], corners[1]); // the top edge twice as thick to the eye: which way is up
    }
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new Float32BufferAttribute(pos, 3));
    geometry.setAttribute("color", new Float32BufferAttribute(col, 3));
    this.set("cameras", new LineSegments(geometry, new LineBasicMaterial({ vertexColors: true })));
    if (up.lengthSq() > 0) this.camera.up.copy(up.normalize());
  }

  // points.json -> prior points coloured by certainty, or by error where GT depth gave one
  addPoints(points, byError) {
    const n = points.view.length;
    const col = new Float32Array(3 * n);
    for (let i = 0; i < n; i++) {
      const e = points.error ? points.error[i] : null;
      const c = byError && e !== null ? rampColour(e / 0.05) : certaintyColour(points.certainty[i]);
      col.set(c, 3 * i);
    }
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new Float32BufferAttribute(points.xyz, 3));
    geometry.setAttribute("color", new Float32BufferAttribute(col, 3));
    this.pointBox = robustBox(points.xyz); // a few stray far priors must not set the view
    const size = this.pointBox.getSize(new Vector3()).length() * 0.004 || 0.01;
    this.set("points", new Points(geometry, new PointsMaterial({ size, vertexColors: true })));
  }

  // what the view frames: the mesh once there is one, else the bulk of the prior points
  bounds() {
    const box = new Box3();
    for (const name of ["mesh", "error"]) if (this.layers[name]) box.expandByObject(this.layers[name]);
    if (box.isEmpty() && this.pointBox) box.copy(this.pointBox);
    return box.isEmpty() ? null : box;
  }

  // look at everything from above and behind the first camera's side
  frame() {
    const box = this.bounds() || (this.layers.cameras ? new Box3().setFromObject(this.layers.cameras) : null);
    if (!box) return;
    const sphere = box.getBoundingSphere(new Sphere());
    // from the side, 35 degrees above the horizon of the cameras' up
    const up = this.camera.up.clone().normalize();
    const side = new Vector3(1, -1.4, 0.3);
    side.addScaledVector(up, -side.dot(up)).normalize();
    const dir = side.multiplyScalar(Math.cos(0.61)).addScaledVector(up, Math.sin(0.61));
    this.camera.position.copy(sphere.center).addScaledVector(dir, sphere.radius * 1.7);
    this.camera.near = sphere.radius / 50;
    this.camera.far = sphere.radius * 20;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(sphere.center);
    this.controls.update();
    this.render();
  }
}

// the box of the 2nd to 98th percentile of flat x, y, z values
function robustBox(xyz) {
  const n = xyz.length / 3;
  const axis = (k) => {
    const v = Float32Array.from({ length: n }, (_, i) => xyz[3 * i + k]).sort();
    return [v[Math.floor(0.02 * (n - 1))], v[Math.ceil(0.98 * (n - 1))]];
  };
  const [x, y, z] = [0, 1, 2].map(axis);
  return n ? new Box3(new Vector3(x[0], y[0], z[0]), new Vector3(x[1], y[1], z[1])) : new Box3();
}

function centre(m) {
  return new Vector3(m[0][3], m[1][3], m[2][3]);
}
