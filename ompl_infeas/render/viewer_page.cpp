#include "ompl_infeas/render/viewer_page.h"

namespace ompl_infeas::render
{
    namespace
    {
        std::string htmlEscaped(const std::string &s)
        {
            std::string e;
            for (const char c : s)
            {
                if (c == '<')
                    e += "&lt;";
                else if (c == '>')
                    e += "&gt;";
                else if (c == '&')
                    e += "&amp;";
                else
                    e += c;
            }
            return e;
        }
    }  // namespace

    std::string viewerPageHead(const std::string &sceneName)
    {
        return R"page(<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>)page" + htmlEscaped(sceneName) +
               R"page( - ompl_infeas viewer</title>
<style>
  html, body { margin: 0; height: 100%; font: 14px sans-serif; background: #f4f4f4; }
  #bar { position: absolute; top: 0; left: 0; right: 0; padding: 8px 12px; background: rgba(255,255,255,0.9);
         display: flex; gap: 10px; align-items: center; }
  #view { position: absolute; top: 44px; left: 0; right: 0; bottom: 0; }
  #label { font-weight: bold; }
  #frame { flex: 1; }
</style>
</head>
<body>
<div id="bar">
  <strong>)page" + htmlEscaped(sceneName) +
               R"page(</strong>
  <button id="previous" title="previous (left arrow)">&#9664;</button>
  <input id="frame" type="range" min="0" max="0" value="0">
  <button id="next" title="next (right arrow)">&#9654;</button>
  <span id="label"></span>
  <span>drag: turn, wheel: zoom</span>
</div>
<div id="view"></div>
<script>
// Before three.js loads: every error, from it or from the page, is reported with one prefix, so
// that a headless browser's console log tells a broken page from a working one.
(function () {
  const report = console.error.bind(console);
  console.error = function () { report('ompl_infeas viewer error: ' + Array.from(arguments).join(' ')); };
  window.addEventListener('error', function (e) { console.error(e.message); });
})();
</script>
)page";
    }

    std::string viewerPageScript()
    {
        return R"page(<script>
(function () {
  'use strict';
  const data = VIEWER_DATA;
  const container = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  container.appendChild(renderer.domElement);
  const world = new THREE.Scene();
  world.background = new THREE.Color(0xf4f4f4);
  world.add(new THREE.HemisphereLight(0xffffff, 0x555555, 1.0));
  const sun = new THREE.DirectionalLight(0xffffff, 0.7);
  sun.position.set(3, -2, 5);
  world.add(sun);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  camera.up.set(0, 0, 1);  // scene files are z-up

  // Obstacles, posed by their rotation (row-major) and translation; cylinders along z.
  const bounds = new THREE.Box3();
  const obstacleMaterial = new THREE.MeshLambertMaterial({ color: 0x8a8f96, transparent: true, opacity: 0.55 });
  for (const o of data.obstacles) {
    let geometry;
    if (o.type === 'box') {
      geometry = new THREE.BoxGeometry(2 * o.size[0], 2 * o.size[1], 2 * o.size[2]);
    } else if (o.type === 'cylinder') {
      geometry = new THREE.CylinderGeometry(o.size[0], o.size[0], 2 * o.size[1], 40);
      geometry.rotateX(Math.PI / 2);
    } else {
      geometry = new THREE.SphereGeometry(o.size[0], 32, 16);
    }
    const mesh = new THREE.Mesh(geometry, obstacleMaterial);
    const r = o.rotation, t = o.translation;
    mesh.matrixAutoUpdate = false;
    mesh.matrix.set(r[0], r[1], r[2], t[0], r[3], r[4], r[5], t[1], r[6], r[7], r[8], t[2], 0, 0, 0, 1);
    mesh.updateMatrixWorld(true);
    world.add(mesh);
    bounds.expandByObject(mesh);
  }

  // One group of spheres per frame; start and goal stay as faint references behind proof points.
  const unitSphere = new THREE.SphereGeometry(1, 20, 12);
  function material(label, faint) {
    const colour = label === 'start' ? 0x1a4de6 : label === 'goal' ? 0xf29a0d
      : label.endsWith('FREE') ? 0x1aa633 : 0xd9261a;
    return new THREE.MeshLambertMaterial({ color: colour, transparent: faint, opacity: faint ? 0.18 : 1.0 });
  }
  function robot(frame, faint) {
    const group = new THREE.Group();
    const m = material(frame.label, faint);
    for (const s of frame.spheres) {
      const mesh = new THREE.Mesh(unitSphere, m);
      mesh.position.set(s[0], s[1], s[2]);
      mesh.scale.setScalar(s[3]);
      group.add(mesh);
    }
    return group;
  }
  const robots = data.frames.map(function (f) { return robot(f, false); });
  const faintStart = robot(data.frames[0], true), faintGoal = robot(data.frames[1], true);
  for (const g of robots) { world.add(g); g.updateMatrixWorld(true); bounds.expandByObject(g); }
  world.add(faintStart);
  world.add(faintGoal);

  // A turntable camera about the middle of everything drawn.
  const target = bounds.getCenter(new THREE.Vector3());
  let radius = 1.8 * bounds.getSize(new THREE.Vector3()).length() + 1e-3;
  let theta = -Math.PI / 3, phi = Math.PI / 3;
  function place() {
    camera.position.set(target.x + radius * Math.sin(phi) * Math.cos(theta),
                        target.y + radius * Math.sin(phi) * Math.sin(theta),
                        target.z + radius * Math.cos(phi));
    camera.lookAt(target);
  }

  const slider = document.getElementById('frame');
  const label = document.getElementById('label');
  slider.max = String(data.frames.length - 1);
  let current = 0;
  function show(k) {
    current = Math.max(0, Math.min(data.frames.length - 1, k));
    slider.value = String(current);
    robots.forEach(function (g, i) { g.visible = i === current; });
    faintStart.visible = current !== 0;
    faintGoal.visible = current !== 1;
    label.textContent = (current + 1) + ' / ' + data.frames.length + ': ' + data.frames[current].label;
    draw();
  }
  function draw() {
    const w = container.clientWidth || 800, h = container.clientHeight || 600;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = w + 'px';
    renderer.domElement.style.height = h + 'px';
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    place();
    renderer.render(world, camera);
  }

  document.getElementById('previous').addEventListener('click', function () { show(current - 1); });
  document.getElementById('next').addEventListener('click', function () { show(current + 1); });
  slider.addEventListener('input', function () { show(Number(slider.value)); });
  window.addEventListener('keydown', function (e) {
    if (e.key === 'ArrowLeft') show(current - 1);
    if (e.key === 'ArrowRight') show(current + 1);
  });
  let dragging = null;
  renderer.domElement.addEventListener('pointerdown', function (e) { dragging = [e.clientX, e.clientY]; });
  window.addEventListener('pointerup', function () { dragging = null; });
  window.addEventListener('pointermove', function (e) {
    if (!dragging) return;
    theta -= 0.01 * (e.clientX - dragging[0]);
    phi = Math.max(0.05, Math.min(Math.PI - 0.05, phi - 0.01 * (e.clientY - dragging[1])));
    dragging = [e.clientX, e.clientY];
    draw();
  });
  renderer.domElement.addEventListener('wheel', function (e) {
    e.preventDefault();
    radius *= Math.exp(0.001 * e.deltaY);
    draw();
  }, { passive: false });
  window.addEventListener('resize', draw);

  show(0);
  console.log('ompl_infeas viewer ready: ' + data.frames.length + ' frames, ' + data.obstacles.length + ' obstacles');
})();
</script>
)page";
    }

    std::string viewerPageTail()
    {
        return "</body>\n</html>\n";
    }
}  // namespace ompl_infeas::render
