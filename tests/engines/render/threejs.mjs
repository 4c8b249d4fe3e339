// three.js's own renderer: a unit sphere (SphereGeometry, 128 x 64 like
// sh9's UV sphere), MeshLambertMaterial of linear albedo 0.8, lit only by a
// LightProbe built from `sh9 export --format threejs` (no other light, no
// environment map), drawn into a float render target: linear radiance,
// no tone mapping, no output colour-space conversion (a render target is
// linear). The camera is sh9 render's: the scene's eye (0, 0, d) is the
// probe-frame (0, 0, -d) (sh9::frame::PROBE_FROM_SCENE), looking at the
// origin with +y up, in three.js's frame (X = z_probe, Y = y_probe,
// Z = x_probe), i.e. at (-d, 0, 0). Screen right is three.js's +Z = the
// probe's +x, as in sh9's image: no mirror.
import * as THREE from 'three';

window.renderThree = ({ coefficients, size, distance, fov }) => {
  const renderer = new THREE.WebGLRenderer({ antialias: false });
  renderer.setPixelRatio(1);
  renderer.setSize(size, size, false);
  const target = new THREE.WebGLRenderTarget(size, size, { type: THREE.FloatType, samples: 0 });
  const scene = new THREE.Scene();
  const sh = new THREE.SphericalHarmonics3().fromArray(coefficients);
  scene.add(new THREE.LightProbe(sh, 1));
  const material = new THREE.MeshLambertMaterial();
  material.color.setRGB(0.8, 0.8, 0.8, THREE.LinearSRGBColorSpace);
  scene.add(new THREE.Mesh(new THREE.SphereGeometry(1, 128, 64), material));
  const camera = new THREE.PerspectiveCamera(fov, 1, 0.1, 100);
  camera.position.set(-distance, 0, 0);
  camera.up.set(0, 1, 0);
  camera.lookAt(0, 0, 0);
  renderer.setRenderTarget(target);
  renderer.setClearColor(0x000000, 0);
  renderer.render(scene, camera);
  const px = new Float32Array(size * size * 4);
  renderer.readRenderTargetPixels(target, 0, 0, size, size, px);
  const gl = renderer.getContext();
  const info = { renderer: gl.getParameter(gl.RENDERER), version: gl.getParameter(gl.VERSION), three: THREE.REVISION };
  renderer.dispose();
  return { pixels: Array.from(px), info };
};
