/* IAC animation player: draws the scene JSON of diagrams/animation/animation_json.h with three.js.
   World frame W: right-handed, z up, metres; planar runs lie in z = 0, drawn as the floor.
   URL hash: #t=3.25 shows t = 3.25 s paused; &slider moves the time slider there instead
   (an "input" event, as a user's drag); &paused pauses; &robot=0 hides the bodies;
   &size=960x640 fixes the drawing's size in CSS px, whatever the window (reproducible
   screenshots: headless Chromium's window differs between --dump-dom and --screenshot).
   After each drawn frame <body> carries data-status="ready", data-t (s) and
   data-robot-box ("left top right bottom" of the bodies on screen, CSS px). */
(function () {
  "use strict";

  const SPEEDS = [0.25, 0.5, 1, 2, 4, 8];
  /// Camera direction from the target, degrees; the 3-D one is AnimationStill's view.
  const VIEWS = {
    planar: { azimuth: -90, elevation: 75 },
    spatial: { azimuth: -55, elevation: 25 },
  };
  const COLOURS = { background: 0x1b1f27, grid: 0x4a5263, desired: 0x4cc9f0, flown: 0xffb703,
    obstacle: 0xe63946 };

  // ---- Scene data ------------------------------------------------------------------------

  function readScene() {
    const scene = JSON.parse(document.getElementById("scene").textContent);
    if (!scene.t || scene.t.length === 0) throw new Error("the scene has no frames");
    return scene;
  }

  /// The options of a URL hash "#t=3.25&slider&paused&robot=0&size=960x640".
  function parseHash(hash) {
    const options = { t: null, slider: false, paused: false, robot: true, size: null };
    for (const part of hash.replace(/^#/, "").split("&")) {
      const [key, value] = part.split("=");
      if (key === "t" && value && isFinite(Number(value))) {
        options.t = Number(value);
        options.paused = true;
      } else if (key === "slider") {
        options.slider = true;
      } else if (key === "paused") {
        options.paused = true;
      } else if (key === "robot") {
        options.robot = value !== "0";
      } else if (key === "size" && /^\d+x\d+$/.test(value || "")) {
        const [width, height] = value.split("x").map(Number);
        options.size = { width: width, height: height };
      }
    }
    return options;
  }

  /// A three.js quaternion from [w, x, y, z].
  function quaternion(q) {
    return new THREE.Quaternion(q[1], q[2], q[3], q[0]).normalize();
  }

  /// The index k of the last frame with times[k] <= t (0 before the first).
  function frameIndex(times, t) {
    let low = 0;
    let high = times.length - 1;
    while (low < high) {
      const middle = (low + high + 1) >> 1;
      if (times[middle] <= t) low = middle;
      else high = middle - 1;
    }
    return low;
  }

  // ---- Bodies ----------------------------------------------------------------------------

  /// A cylinder or capsule whose axis is its frame's z axis.
  function axialShape(kind, radius, length, material) {
    const group = new THREE.Group();
    const cylinder = new THREE.Mesh(
      new THREE.CylinderBufferGeometry(radius, radius, length, 32), material);
    cylinder.rotation.x = Math.PI / 2;  // three's cylinder runs along y
    group.add(cylinder);
    if (kind === "capsule") {
      for (const end of [-1, 1]) {
        const cap = new THREE.Mesh(new THREE.SphereBufferGeometry(radius, 32, 16), material);
        cap.position.z = end * length / 2;
        group.add(cap);
      }
    }
    return group;
  }

  /// The bytes of a base64 string (a mesh file inlined in the scene).
  function decodeBase64(text) {
    const binary = atob(text);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
    return bytes;
  }

  /// A mesh file's object, parsed with three.js's own loader for its format, at its scale.
  function meshObject(shape, material) {
    const bytes = decodeBase64(shape.data);
    let object;
    if (shape.format === "stl") {
      const geometry = new THREE.STLLoader().parse(bytes.buffer);
      geometry.computeVertexNormals();  // a file's facet normals may be zero (they often are)
      object = new THREE.Mesh(geometry, material);
    } else {
      const text = new TextDecoder().decode(bytes);
      if (shape.format === "obj") {
        object = new THREE.OBJLoader().parse(text);
        object.traverse((child) => { if (child.isMesh) child.material = material; });
      } else {  // dae: its own materials; its vertices in the link frame, as ROS reads them
        object = new THREE.ColladaLoader().parse(text, "").scene;
        // three turns a Z_UP file to its Y-up world; our world is Z-up (REP 103), where a
        // Z_UP file is already upright and a Y_UP file is turned by +90 deg about x.
        const zUp = Math.abs(object.rotation.x + Math.PI / 2) < 1e-9;
        object.rotation.set(zUp ? 0 : Math.PI / 2, 0, 0);
      }
    }
    const group = new THREE.Group();
    object.scale.fromArray(shape.size);
    group.add(object);
    return group;
  }

  function shapeObject(shape) {
    const material = new THREE.MeshPhongMaterial({ color: shape.colour, shininess: 40 });
    const [a, b, c] = shape.size;
    let object;
    if (shape.kind === "mesh") {
      object = meshObject(shape, material);
    } else if (shape.kind === "box") {
      object = new THREE.Mesh(new THREE.BoxBufferGeometry(a, b, c), material);
    } else if (shape.kind === "sphere") {
      object = new THREE.Mesh(new THREE.SphereBufferGeometry(a, 32, 16), material);
    } else {
      object = axialShape(shape.kind, a, b, material);
    }
    object.position.fromArray(shape.p);
    object.quaternion.copy(quaternion(shape.q));
    return object;
  }

  function bodyObject(body) {
    const group = new THREE.Group();
    group.name = body.name;
    for (const shape of body.shapes) group.add(shapeObject(shape));
    return group;
  }

  /// Places every body as at frame k, or between frames k and k + 1 by `alpha` in [0, 1).
  function placeBodies(view, k, alpha) {
    const scene = view.scene;
    const next = Math.min(k + 1, scene.t.length - 1);
    const a = scene.poses[k];
    const b = scene.poses[next];
    view.bodies.forEach(function (body, i) {
      const o = 7 * i;
      body.position.set(a[o], a[o + 1], a[o + 2]).lerp(
        new THREE.Vector3(b[o], b[o + 1], b[o + 2]), alpha);
      body.quaternion.copy(quaternion(a.slice(o + 3, o + 7))).slerp(
        quaternion(b.slice(o + 3, o + 7)), alpha);
      body.visible = view.robotShown && scene.visible[k][i] === "1";
    });
  }

  // ---- Paths, obstacles, floor -----------------------------------------------------------

  function pathLine(points, material) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.Float32BufferAttribute(points.flat(), 3));
    const line = new THREE.Line(geometry, material);
    line.computeLineDistances();
    return line;
  }

  /// The desired (dashed) and flown paths; `extent` (m) sets the dashes.
  function pathLines(scene, extent) {
    const desired = pathLine(scene.desired, new THREE.LineDashedMaterial(
      { color: COLOURS.desired, dashSize: extent / 80, gapSize: extent / 120 }));
    const flown = pathLine(scene.ee, new THREE.LineBasicMaterial({ color: COLOURS.flown }));
    return { desired: desired, flown: flown };
  }

  function pointMarker(colour, radius, wireframe) {
    return new THREE.Mesh(new THREE.SphereBufferGeometry(radius, 16, 8),
      new THREE.MeshBasicMaterial({ color: colour, wireframe: wireframe }));
  }

  function obstacleObject(obstacle, planar) {
    const material = new THREE.MeshBasicMaterial({ color: COLOURS.obstacle, transparent: true,
      opacity: 0.35, side: THREE.DoubleSide, depthWrite: false });
    const geometry = planar ? new THREE.CircleBufferGeometry(obstacle.r, 64)
      : new THREE.SphereBufferGeometry(obstacle.r, 48, 24);
    const object = new THREE.Mesh(geometry, material);
    object.position.fromArray(obstacle.c);
    return object;
  }

  /// A grid in the plane z = `z` covering `bounds`, lines every 0.1, 0.5 or 1 m.
  function floorGrid(bounds, z) {
    const extent = Math.max(bounds.max.x - bounds.min.x, bounds.max.y - bounds.min.y);
    const step = extent > 8 ? 1 : extent > 2 ? 0.5 : 0.1;
    const divisions = Math.ceil(1.2 * extent / step);
    const grid = new THREE.GridHelper(divisions * step, divisions, COLOURS.grid, COLOURS.grid);
    grid.rotation.x = Math.PI / 2;  // three's grid lies in x-z
    const centre = bounds.getCenter(new THREE.Vector3());
    grid.position.set(Math.round(centre.x / step) * step, Math.round(centre.y / step) * step, z);
    return grid;
  }

  /// The world box of the bodies over (at most 200) frames, the paths and the obstacles.
  function sceneBounds(view) {
    const scene = view.scene;
    const bounds = new THREE.Box3();
    const stride = Math.max(1, Math.floor(scene.t.length / 200));
    for (let k = 0; k < scene.t.length; k += stride) {
      placeBodies(view, k, 0);
      view.bodies.forEach(function (body, i) {
        if (scene.visible[k][i] === "1") bounds.expandByObject(body);
      });
    }
    for (const point of scene.ee.concat(scene.desired)) {
      bounds.expandByPoint(new THREE.Vector3().fromArray(point));
    }
    for (const obstacle of scene.obstacles) {
      const centre = new THREE.Vector3().fromArray(obstacle.c);
      bounds.union(new THREE.Box3().setFromCenterAndSize(centre,
        new THREE.Vector3(2, 2, 2).multiplyScalar(obstacle.r)));
    }
    return bounds;
  }

  // ---- Three.js world --------------------------------------------------------------------

  /// The drawing's size, CSS px: fixed by the URL hash, else the container's.
  function drawingSize(view) {
    const container = document.getElementById("view");
    return view.fixedSize || { width: container.clientWidth, height: container.clientHeight };
  }

  function createRenderer(container, size) {
    let renderer;
    try {
      renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (error) {
      throw new Error("WebGL is not available in this browser: " + error.message);
    }
    renderer.setPixelRatio(window.devicePixelRatio);
    renderer.setSize(size.width, size.height);
    renderer.setClearColor(COLOURS.background);
    renderer.domElement.addEventListener("webglcontextlost", function () {
      window.iacReportError("the WebGL context was lost");
    });
    container.appendChild(renderer.domElement);
    return renderer;
  }

  function addLights(world) {
    world.add(new THREE.HemisphereLight(0xffffff, 0x40444c, 0.75));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(1, -2, 3);
    world.add(sun);
  }

  /// Bodies, paths, markers, obstacles, axes and (planar runs) the floor, in `view.world`.
  function populate(view) {
    const scene = view.scene;
    view.bodies = scene.bodies.map(bodyObject);
    view.bodies.forEach(function (body) { view.world.add(body); });
    view.bounds = sceneBounds(view);
    const extent = Math.max(view.bounds.getSize(new THREE.Vector3()).length(), 1e-3);
    view.paths = pathLines(scene, extent);
    view.eeMarker = pointMarker(COLOURS.flown, extent / 200, false);
    view.desiredMarker = pointMarker(COLOURS.desired, extent / 120, true);
    const markers = [view.eeMarker, view.desiredMarker];
    for (const object of [view.paths.desired, view.paths.flown].concat(markers)) {
      view.world.add(object);
    }
    for (const obstacle of scene.obstacles) view.world.add(obstacleObject(obstacle, scene.planar));
    // The world axes at W's origin, drawn over the bodies (often inside the base).
    const axes = new THREE.AxesHelper(extent / 6);
    axes.material.depthTest = false;
    axes.renderOrder = 1;
    view.world.add(axes);
    if (scene.planar) view.world.add(floorGrid(view.bounds, view.bounds.min.z - extent / 1000));
    addLights(view.world);
  }

  /// Points the camera at the scene's bounds from the run's view direction.
  function placeCamera(view) {
    const camera = view.camera;
    const direction = view.scene.planar ? VIEWS.planar : VIEWS.spatial;
    const azimuth = THREE.Math.degToRad(direction.azimuth);
    const elevation = THREE.Math.degToRad(direction.elevation);
    const sphere = view.bounds.getBoundingSphere(new THREE.Sphere());
    const radius = Math.max(sphere.radius, 1e-3);
    const halfFov = THREE.Math.degToRad(camera.fov / 2);
    const fit = Math.min(Math.tan(halfFov), Math.tan(halfFov) * camera.aspect);
    const distance = 1.1 * radius / Math.sin(Math.atan(fit));
    camera.position.set(Math.cos(elevation) * Math.cos(azimuth),
      Math.cos(elevation) * Math.sin(azimuth), Math.sin(elevation))
      .multiplyScalar(distance).add(sphere.center);
    camera.near = distance / 100;
    camera.far = distance * 10;
    camera.updateProjectionMatrix();
    view.controls.target.copy(sphere.center);
    view.controls.update();
  }

  function createView(scene, options) {
    const container = document.getElementById("view");
    const view = { scene: scene, robotShown: options.robot, fixedSize: options.size,
      world: new THREE.Scene() };
    const size = drawingSize(view);
    view.renderer = createRenderer(container, size);
    view.camera = new THREE.PerspectiveCamera(40, size.width / Math.max(size.height, 1), 0.01, 100);
    view.camera.up.set(0, 0, 1);
    view.controls = new THREE.OrbitControls(view.camera, view.renderer.domElement);
    populate(view);
    placeCamera(view);
    return view;
  }

  // ---- Drawing a time --------------------------------------------------------------------

  /// The bodies' box on the drawing at the last drawn frame (CSS px from the drawing's top
  /// left corner, which is the window's), or null if none is visible.
  function robotScreenBox(view) {
    const box = new THREE.Box3();
    view.bodies.forEach(function (body) { if (body.visible) box.expandByObject(body); });
    if (box.isEmpty()) return null;
    const canvas = view.renderer.domElement.getBoundingClientRect();
    const screen = new THREE.Box2();
    for (let corner = 0; corner < 8; ++corner) {
      const point = new THREE.Vector3(corner & 1 ? box.max.x : box.min.x,
        corner & 2 ? box.max.y : box.min.y, corner & 4 ? box.max.z : box.min.z);
      point.project(view.camera);
      screen.expandByPoint(new THREE.Vector2((point.x + 1) / 2 * canvas.width,
        (1 - point.y) / 2 * canvas.height));
    }
    return [screen.min.x, screen.min.y, screen.max.x, screen.max.y].map(Math.round);
  }

  function formatError(metres) {
    return metres < 1 ? (1000 * metres).toPrecision(3) + " mm" : metres.toPrecision(4) + " m";
  }

  function showReadout(view, k, t) {
    const scene = view.scene;
    document.getElementById("values").textContent = "t = " + t.toFixed(3) + " s   error = " +
      formatError(scene.error[k]) + "\nframe " + (k + 1) + " of " + scene.t.length +
      " (of " + scene.frames_in_run + " in the run)";
    document.getElementById("time").value = String(t);
  }

  /// Places everything at time t (s, clamped to the run), draws, and reports on <body>.
  function drawTime(view, t) {
    const times = view.scene.t;
    const clamped = Math.min(Math.max(t, times[0]), times[times.length - 1]);
    const k = frameIndex(times, clamped);
    const span = k + 1 < times.length ? times[k + 1] - times[k] : 1;
    const alpha = Math.min(Math.max((clamped - times[k]) / span, 0), 1);
    placeBodies(view, k, alpha);
    const next = Math.min(k + 1, times.length - 1);
    const lerp = function (points) {
      return new THREE.Vector3().fromArray(points[k]).lerp(
        new THREE.Vector3().fromArray(points[next]), alpha);
    };
    view.eeMarker.position.copy(lerp(view.scene.ee));
    view.desiredMarker.position.copy(lerp(view.scene.desired));
    view.paths.flown.geometry.setDrawRange(0, k + 1);
    showReadout(view, k, clamped);
    view.renderer.render(view.world, view.camera);
    markReady(view, clamped);
  }

  function markReady(view, t) {
    const body = document.body;
    if (body.dataset.status === "error") return;
    const box = robotScreenBox(view);
    body.dataset.status = "ready";
    body.dataset.t = String(t);
    body.dataset.robotBox = box ? box.join(" ") : "";
  }

  // ---- Controls --------------------------------------------------------------------------

  function setPlaying(player, playing) {
    player.playing = playing;
    player.lastNow = null;
    document.getElementById("play").textContent = playing ? "Pause" : "Play";
  }

  function seek(player, t) {
    player.t = t;
    player.dirty = true;
  }

  function addMarkers(player) {
    const times = player.view.scene.t;
    const start = times[0];
    const span = Math.max(times[times.length - 1] - start, 1e-9);
    const markers = document.getElementById("markers");
    for (const marker of player.view.scene.markers) {
      const button = document.createElement("button");
      button.className = "marker";
      button.type = "button";
      button.textContent = marker.name;
      button.title = marker.name + " at t = " + marker.t + " s";
      button.style.left = Math.min(Math.max(100 * (marker.t - start) / span, 0), 100) + "%";
      button.addEventListener("click", function () {
        setPlaying(player, false);
        seek(player, marker.t);
      });
      markers.appendChild(button);
    }
  }

  function bindControls(player) {
    const times = player.view.scene.t;
    const slider = document.getElementById("time");
    slider.min = String(times[0]);
    slider.max = String(times[times.length - 1]);
    slider.addEventListener("input", function () {
      setPlaying(player, false);
      seek(player, Number(slider.value));
    });
    document.getElementById("play").addEventListener("click", function () {
      if (!player.playing && player.t >= times[times.length - 1]) seek(player, times[0]);
      setPlaying(player, !player.playing);
    });
    const speed = document.getElementById("speed");
    for (const value of SPEEDS) {
      speed.add(new Option(value + "x", String(value), value === 1, value === 1));
    }
    speed.addEventListener("change", function () { player.speed = Number(speed.value); });
    player.view.controls.addEventListener("change", function () { player.dirty = true; });
    window.addEventListener("resize", function () { resize(player); });
    window.addEventListener("hashchange", function () { applyHash(player); });
    addMarkers(player);
  }

  function resize(player) {
    const view = player.view;
    const size = drawingSize(view);
    view.camera.aspect = size.width / Math.max(size.height, 1);
    view.camera.updateProjectionMatrix();
    view.renderer.setSize(size.width, size.height);
    player.dirty = true;
  }

  function applyHash(player) {
    const options = parseHash(window.location.hash);
    player.view.robotShown = options.robot;
    player.view.fixedSize = options.size;
    resize(player);
    setPlaying(player, !options.paused);
    if (options.t !== null && options.slider) {
      const slider = document.getElementById("time");
      slider.value = String(options.t);
      slider.dispatchEvent(new Event("input"));
    } else if (options.t !== null) {
      seek(player, options.t);
    }
    player.dirty = true;
  }

  /// One animation frame: advance time while playing (looping at the end), draw if needed.
  function tick(player, now) {
    if (player.playing) {
      const times = player.view.scene.t;
      const end = times[times.length - 1];
      if (player.lastNow !== null) {
        const next = player.t + player.speed * (now - player.lastNow) / 1000;
        seek(player, next > end ? times[0] : next);
      }
      player.lastNow = now;
    }
    if (player.dirty) {
      player.dirty = false;
      drawTime(player.view, player.t);
    }
    window.requestAnimationFrame(function (later) { tick(player, later); });
  }

  function start() {
    const scene = readScene();
    const options = parseHash(window.location.hash);
    document.getElementById("title").textContent = scene.title;
    const player = { view: createView(scene, options), t: scene.t[0], speed: 1, playing: false,
      lastNow: null, dirty: true };
    bindControls(player);
    applyHash(player);
    drawTime(player.view, player.t);  // the requested frame, drawn before the first animation frame
    window.requestAnimationFrame(function (now) { tick(player, now); });
  }

  try {
    start();
  } catch (error) {
    window.iacReportError("the player failed: " + (error && error.stack ? error.stack : error));
  }
})();
