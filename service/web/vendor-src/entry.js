// What the page uses of three.js, bundled into one pinned, minified ES module: `npm ci && npm run build`
// (service/web/static/viewer3d.js imports exactly these; add a name here when it needs another).
export { AmbientLight, Box3, BufferGeometry, Color, DirectionalLight, FrontSide, Float32BufferAttribute, HemisphereLight, LineBasicMaterial, LineSegments, Mesh, MeshStandardMaterial, PerspectiveCamera, Points, PointsMaterial, Scene, Sphere, Vector3, WebGLRenderer } from "three";
export { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
export { PLYLoader } from "three/examples/jsm/loaders/PLYLoader.js";
