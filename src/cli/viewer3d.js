// The 3-D view of sensorplan's viewer page (src/cli/viewer.html) of an arm run: the obstacles and the
// arm's collision shapes as three.js meshes (data.view3d, written by src/cli/Viewer3d.cpp), the arm
// posed per frame from data.poses, the tool's path, the failed moves, the task plane textured with
// the top view's cells. Z up; drawn on demand (a frame shown, the camera moved, a resize). Inlined
// after three.js and its OrbitControls (Debian's libjs-three) by CMake, into arm runs' pages only.
// run: what the page knows of the run (viewer.html's call); returns {resize(w, h), draw(frame)}, or
// null when the browser gives no WebGL. For tests, body's data-view3d is "drawn" once it has drawn (or
// why not), data-view3d-rect its canvas's place on the page (x, y, width, height) and data-view3d-arm
// / data-view3d-obstacles the boxes (x0,y0,x1,y1, canvas pixels) where the arm and the obstacles project.
"use strict";
window.sensorplanView3d = function (run) {
  const { data, N, cols, rows, cellCanvas, tracePoints, traceEnd, failures, cellX, cellY } = run;
  const box = document.getElementById("view3d-box");
  const canvas3 = document.getElementById("view3d");
  box.hidden = false;
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ canvas: canvas3, antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    box.querySelector("p").textContent = "No 3-D view: this browser gives no WebGL (" + e.message + ")";
    document.body.dataset.view3d = "no WebGL";
    return null;
  }
  renderer.setClearColor(0xffffff, 1);
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const v3 = data.view3d;
  const world = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, 4 / 3, 0.01, 200);
  camera.up.set(0, 0, 1);
  world.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.65);
  sun.position.set(1.5, -2, 3);
  world.add(sun);

  // Each geometry once (a mesh shared by several obstacles or links is built once).
  const built = v3.geometries.map((g) => {
    if (g.type === "box") return new THREE.BoxBufferGeometry(g.size[0], g.size[1], g.size[2]);
    if (g.type === "sphere") return new THREE.SphereBufferGeometry(g.radius, 20, 14);
    if (g.type === "cylinder") return new THREE.CylinderBufferGeometry(g.radius, g.radius, g.length, 28).rotateX(Math.PI / 2);
    if (g.type === "capsule")
      return { capsule: true, length: g.length, body: new THREE.CylinderBufferGeometry(g.radius, g.radius, g.length, 20)
                 .rotateX(Math.PI / 2), cap: new THREE.SphereBufferGeometry(g.radius, 20, 14) };
    const geometry = new THREE.BufferGeometry();
    const v = new Float32Array(g.v.length);
    for (let k = 0; k < g.v.length; ++k) v[k] = g.v[k] * v3.unit;
    geometry.setAttribute("position", new THREE.BufferAttribute(v, 3));
    geometry.setIndex(g.t);
    geometry.computeVertexNormals();
    return geometry;
  });
  function object(index, material) {
    const g = built[index];
    if (!g.capsule) return new THREE.Mesh(g, material);
    const group = new THREE.Group();
    group.add(new THREE.Mesh(g.body, material));
    for (const end of [-0.5, 0.5]) {
      const cap = new THREE.Mesh(g.cap, material);
      cap.position.set(0, 0, end * g.length);
      group.add(cap);
    }
    return group;
  }
  function place(o, p, at) {
    o.position.set(p[at], p[at + 1], p[at + 2]);
    o.quaternion.set(p[at + 3], p[at + 4], p[at + 5], p[at + 6]);
  }
  const obstacleMaterial = new THREE.MeshLambertMaterial({ color: 0xb8743f, transparent: true, opacity: 0.72,
                                                           side: THREE.DoubleSide });
  const obstacles = new THREE.Group();
  for (const o of v3.obstacles) {
    const m = object(o.g, obstacleMaterial);
    place(m, o.pose, 0);
    obstacles.add(m);
  }
  world.add(obstacles);
  // The arm: one group per link of v3.links, its shapes at their offsets; the start as a grey ghost.
  function arm(material) {
    const links = v3.links.map(() => new THREE.Group());
    for (const s of v3.shapes) {
      const m = object(s.g, material);
      place(m, s.offset, 0);
      links[s.link].add(m);
    }
    const group = new THREE.Group();
    for (const l of links) group.add(l);
    world.add(group);
    return { group: group, pose: (p) => links.forEach((l, i) => place(l, p, 3 + 7 * i)) };
  }
  const ghost = arm(new THREE.MeshLambertMaterial({ color: 0x888888, transparent: true, opacity: 0.22,
                                                    depthWrite: false }));
  ghost.pose(data.start_pose);
  const posed = arm(new THREE.MeshLambertMaterial({ color: 0x3f6fb8, side: THREE.DoubleSide }));

  // The task plane, textured with the top view's cell canvas (cleaned cells, unreachable ones).
  const g = data.grid, z = v3.tool_z;
  const cellTexture = new THREE.CanvasTexture(cellCanvas);
  cellTexture.magFilter = THREE.NearestFilter;
  cellTexture.minFilter = THREE.NearestFilter;
  cellTexture.generateMipmaps = false;
  const plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(g.cell_size * cols, g.cell_size * rows),
                               new THREE.MeshBasicMaterial({ map: cellTexture, transparent: true, opacity: 0.6,
                                                             side: THREE.DoubleSide, depthWrite: false }));
  plane.position.set(g.origin[0] + g.cell_size * cols / 2, g.origin[1] + g.cell_size * rows / 2, z);
  world.add(plane);

  // The tool's path: the top view's trace points, their z running from one frame's tool to the next's.
  const path = new Float32Array(tracePoints.length / 2 * 3);
  let previousZ = data.start_pose[2];
  for (let f = 0, k = 0; f < N; ++f) {
    const to = traceEnd[f], from = f === 0 ? 0 : traceEnd[f - 1], n = (to - from) / 2, z1 = data.poses[f][2];
    for (let i = 0; i < n; ++i, k += 2) {
      const t = n === 1 ? 1 : i / (n - 1);
      path[k / 2 * 3] = tracePoints[k]; path[k / 2 * 3 + 1] = tracePoints[k + 1];
      path[k / 2 * 3 + 2] = previousZ + (z1 - previousZ) * t;
    }
    previousZ = z1;
  }
  const pathGeometry = new THREE.BufferGeometry();
  pathGeometry.setAttribute("position", new THREE.BufferAttribute(path, 3));
  world.add(new THREE.Line(pathGeometry, new THREE.LineBasicMaterial({ color: 0x2f6fd0 })));
  if (data.start_motion && N > 0) {  // the written start's motion to its vertex, as the top view draws it
    const m = data.start_motion, n = m.length / 2, at = new Float32Array(3 * n);
    for (let i = 0; i < n; ++i) {
      at[3 * i] = m[2 * i]; at[3 * i + 1] = m[2 * i + 1];
      at[3 * i + 2] = data.start_pose[2] + (data.poses[0][2] - data.start_pose[2]) * (n === 1 ? 1 : i / (n - 1));
    }
    const startGeometry = new THREE.BufferGeometry();
    startGeometry.setAttribute("position", new THREE.BufferAttribute(at, 3));
    world.add(new THREE.Line(startGeometry, new THREE.LineBasicMaterial({ color: 0x1a9a3a })));
  }
  // The failed moves where the tool aimed (on the task plane), in frame order: drawn up to the frame shown.
  const failedAt = new Float32Array(3 * failures.length);
  failures.forEach((f, i) => { failedAt[3 * i] = f.a; failedAt[3 * i + 1] = f.b; failedAt[3 * i + 2] = z; });
  const failedGeometry = new THREE.BufferGeometry();
  failedGeometry.setAttribute("position", new THREE.BufferAttribute(failedAt, 3));
  world.add(new THREE.Points(failedGeometry, new THREE.PointsMaterial({ color: 0xdd0000, size: 6,
                                                                      sizeAttenuation: false })));
  if (data.goal_point || data.goal_cell !== null) {
    const at = data.goal_point ? data.goal_point : [g.origin[0] + g.cell_size * (cellX(data.goal_cell) + 0.5),
                                                    g.origin[1] + g.cell_size * (cellY(data.goal_cell) + 0.5)];
    const ring = new THREE.Mesh(new THREE.TorusBufferGeometry(Math.max(0.02, 0.4 * g.cell_size), 0.006, 8, 40),
                                new THREE.MeshBasicMaterial({ color: 0xe0a800 }));
    ring.position.set(at[0], at[1], z);
    world.add(ring);
  }

  // The camera looks at the task grid, the arm and the tool's path from the front right, above.
  const bounds = new THREE.Box3().setFromObject(ghost.group);
  bounds.expandByObject(plane);
  for (let k = 0; k < path.length; k += 3) bounds.expandByPoint(new THREE.Vector3(path[k], path[k + 1], path[k + 2]));
  const centre = bounds.getCenter(new THREE.Vector3());
  const radius = Math.max(0.2, bounds.getSize(new THREE.Vector3()).length() / 2);
  camera.position.copy(centre).add(new THREE.Vector3(1.1, -1.6, 0.9).normalize()
    .multiplyScalar(radius / Math.sin(camera.fov * Math.PI / 360) * 0.9));
  camera.near = radius / 100;
  camera.far = radius * 100;
  const controls = new THREE.OrbitControls(camera, canvas3);
  controls.enableKeys = false;  // the arrow keys step frames
  controls.target.copy(centre);
  controls.update();

  // Where a group projects on the canvas (CSS pixels), for tests: "x0,y0,x1,y1".
  function projected(object3) {
    const b = new THREE.Box3().setFromObject(object3), w = canvas3.clientWidth, h = canvas3.clientHeight;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (let c = 0; c < 8; ++c) {
      const p = new THREE.Vector3(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z)
        .project(camera);
      const x = (p.x + 1) / 2 * w, y = (1 - p.y) / 2 * h;
      x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
    }
    const clamp = (v, top) => Math.round(Math.max(0, Math.min(top, v)));
    return [clamp(x0, w), clamp(y0, h), clamp(x1, w), clamp(y1, h)].join(",");
  }
  function render() {
    renderer.render(world, camera);
    const r = canvas3.getBoundingClientRect();
    document.body.dataset.view3dRect = [r.left + window.scrollX + 1, r.top + window.scrollY + 1,
                                        canvas3.clientWidth, canvas3.clientHeight].map(Math.round).join(",");
    document.body.dataset.view3dArm = projected(posed.group);
    document.body.dataset.view3dObstacles = projected(obstacles);
    document.body.dataset.view3d = "drawn";
  }
  controls.addEventListener("change", render);
  return {
    resize: (w, h) => {
      renderer.setSize(w, h);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    },
    draw: (frame) => {
      posed.pose(frame > 0 ? data.poses[frame - 1] : data.start_pose);
      cellTexture.needsUpdate = true;
      pathGeometry.setDrawRange(0, frame > 0 ? traceEnd[frame - 1] / 2 : 0);
      failedGeometry.setDrawRange(0, failures.filter((f) => f.frame <= frame).length);
      render();
    },
  };
};
