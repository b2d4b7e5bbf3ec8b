// The 3D view of a flight: the vehicle's true path coloured by mission phase, its estimate,
// the truck's path and where it stopped, the platform box, the waypoints with their acceptance
// spheres and the touchdown points. NED metres are drawn with three's y up: x east, y up, z south.
DC.ned = (n, e, d) => new THREE.Vector3(e, -d, -n);

DC.pathGeometry = function (cols, xs, ys, zs, colourAt) {
  const pos = [], col = [];
  const x = cols[xs], y = cols[ys], z = cols[zs];
  for (let i = 0; i < x.length; ++i) {
    if (!DC.finite(x[i]) || !DC.finite(y[i]) || !DC.finite(z[i])) continue;
    const p = DC.ned(x[i], y[i], z[i]);
    pos.push(p.x, p.y, p.z);
    if (colourAt) { const c = colourAt(i); col.push(c.r, c.g, c.b); }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.Float32BufferAttribute(pos, 3));
  if (colourAt) g.setAttribute("color", new THREE.Float32BufferAttribute(col, 3));
  return g;
};

DC.buildScene = function (d, summary) {
  const c = d.columns;
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf3f5f8);
  scene.add(new THREE.AmbientLight(0xffffff, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(40, 120, 60);
  scene.add(sun);
  const legend = [];
  const add = (object, name, colour) => { scene.add(object); if (name) legend.push([name, colour]); };

  // The vehicle: each sample takes the colour of the phase it was flown in.
  const phaseAt = (i) => d.phase_names[c.phase[i]] || "idle";
  const colours = {};
  const colourAt = (i) => (colours[phaseAt(i)] ||= new THREE.Color(DC.phaseColour(phaseAt(i))));
  add(new THREE.Line(DC.pathGeometry(c, "x", "y", "z", colourAt), new THREE.LineBasicMaterial({ vertexColors: true })),
      "vehicle (truth, phase colour)", "linear-gradient(90deg,#4e79a7,#59a14f,#edc948,#e15759)");
  add(new THREE.Line(DC.pathGeometry(c, "est_x", "est_y", "est_z"), new THREE.LineBasicMaterial({ color: 0x555555, transparent: true, opacity: 0.45 })),
      "vehicle (estimate)", "#888");
  add(new THREE.Line(DC.pathGeometry(c, "bed_x", "bed_y", "bed_z"), new THREE.LineBasicMaterial({ color: 0x2c3e50 })),
      "truck (cargo bed's centre)", "#2c3e50");

  const solid = (colour) => new THREE.MeshLambertMaterial({ color: colour });
  const last = c.t_s.length - 1;
  if (last >= 0 && DC.finite(c.bed_x[last])) {
    // The truck where the log ends, its long axis along its velocity (the bed is 2.1 m wide).
    const truck = new THREE.Mesh(new THREE.BoxGeometry(2.1, 1.2, 5.5), solid(0x2c3e50));
    const bed = DC.ned(c.bed_x[last], c.bed_y[last], c.bed_z[last]);
    truck.position.set(bed.x, bed.y / 2, bed.z);
    truck.scale.y = Math.max(0.2, bed.y) / 1.2;
    // Local z (the box's length) turned onto (east, -north) of the velocity.
    truck.rotation.y = Math.atan2(c.truck_vy[last] || 0, -(c.truck_vx[last] || 1));
    add(truck, "truck at the end", "#2c3e50");
  }
  if (d.platform && d.platform.every(DC.finite)) {
    const [pn, pe, pd] = d.platform, height = Math.max(0.05, -pd);
    const box = new THREE.Mesh(new THREE.BoxGeometry(2, height, 2), solid(0x9c6b3c));
    const top = DC.ned(pn, pe, pd);
    box.position.set(top.x, height / 2, top.z);
    add(box, "platform (2 m x 2 m)", "#9c6b3c");
  }
  // The log lists the waypoints on every mission; they are drawn where the mission flies them.
  const fliesWaypoints = !summary.phases || summary.phases.some((p) => p.name === "waypoints");
  (fliesWaypoints ? d.waypoints : []).forEach((w, k) => {
    const ball = new THREE.Mesh(new THREE.SphereGeometry(d.acceptance_radius_m, 16, 10),
                                new THREE.MeshBasicMaterial({ color: 0x2e9e44, wireframe: true, transparent: true, opacity: 0.5 }));
    ball.position.copy(DC.ned(w[0], w[1], w[2]));
    add(ball, k === 0 ? "waypoints (acceptance radius)" : null, "#2e9e44");
  });
  // Touchdowns: where the vehicle rested when the referee counted each landing.
  const atTime = (t) => { let i = 0; while (i < last && c.t_s[i + 1] <= t) ++i; return i; };
  for (const p of summary.phases || []) {
    if (!p.success || !DC.finite(p.end_s) || !["sonar_landing", "target_following"].includes(p.name)) continue;
    const i = atTime(p.end_s);
    const dot = new THREE.Mesh(new THREE.SphereGeometry(1.2, 16, 12), solid(p.name === "sonar_landing" ? 0xf1c40f : 0x8e44ad));
    dot.position.copy(DC.ned(c.x[i], c.y[i], c.z[i]));
    add(dot, "touchdown, " + p.name.replace("_", " "), p.name === "sonar_landing" ? "#f1c40f" : "#8e44ad");
  }
  return { scene, legend };
};

DC.drawScene = function (section, d, summary) {
  const width = Math.max(320, section.clientWidth - 28), height = Math.round(Math.min(820, width * 0.85));
  const { scene, legend } = DC.buildScene(d, summary);
  // preserveDrawingBuffer: the picture stays readable after it is shown (a test reads it).
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height);
  const box = new THREE.Box3().setFromObject(scene);
  const centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3()).length();
  const grid = new THREE.GridHelper(Math.ceil(size / 10) * 10 + 20, Math.ceil(size / 10) + 2, 0x9aa5b1, 0xd5dbe1);
  grid.position.set(centre.x, 0, centre.z);
  scene.add(grid);
  const camera = new THREE.PerspectiveCamera(45, width / height, 0.2, 20000);
  // From the south, above: north into the picture and east to the right, as on a map, heights
  // still readable; far enough that the bounding box's sphere nearly fits the picture.
  camera.position.set(centre.x, centre.y + size * 0.75, centre.z + size * 0.85);
  let frames = 0;
  const render = () => { renderer.render(scene, camera); ++frames; };
  section.append(renderer.domElement);
  DC.orbit(camera, renderer.domElement, centre.clone(), render);
  // Where the vehicle was at the instant under the plots' cursor.
  const c = d.columns;
  const marker = new THREE.Mesh(new THREE.SphereGeometry(1.0, 12, 8), new THREE.MeshBasicMaterial({ color: 0x111111 }));
  marker.visible = false;
  scene.add(marker);
  let pending = 0;
  DC.showInstant = (i) => {
    if (!DC.finite(c.x[i]) || !DC.finite(c.y[i]) || !DC.finite(c.z[i])) return;
    marker.position.copy(DC.ned(c.x[i], c.y[i], c.z[i]));
    marker.visible = true;
    // Every synced plot reports the same move: one frame for all of them.
    if (!pending) pending = requestAnimationFrame(() => { pending = 0; render(); });
  };
  legend.push(["the plots' cursor", "#111"]);
  section.append(DC.el("div", { class: "legend" }, ...legend.map(([n, col]) => DC.el("span", { "--c": col }, n))));
  window.dcReport.scene = { canvas: renderer.domElement, frames: () => frames, objects: scene.children.length };
};
