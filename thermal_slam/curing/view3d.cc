#include "thermal_slam/curing/view3d.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_replace.h"
#include "thermal_slam/curing/colour_scale.h"
#include "thermal_slam/curing/svg_plot.h"

namespace thermal_slam {
namespace curing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Quantized values: 0..kMaxCode, kNoValue for a point without one.
constexpr uint16_t kMaxCode = 65534;
constexpr uint16_t kNoValue = 65535;
// Colours of each scale sent to the page (straight lines between them).
constexpr int kColourStops = 33;
// The thinning voxel starts at the measurement grid's spacing and grows by
// this factor until few enough points are left.
constexpr double kFirstVoxel = 0.1;
constexpr double kVoxelGrowth = 1.25;

struct Quantity {
  std::string key;    // "temperature"
  std::string label;  // "latest temperature"
  std::string unit;   // "°C"
  std::vector<double> values;
  ColourScale scale;
};

uint16_t Quantize(double value, double min, double max) {
  if (!std::isfinite(value)) return kNoValue;
  const double s = max > min ? (value - min) / (max - min) : 0.;
  return static_cast<uint16_t>(std::lround(std::clamp(s, 0., 1.) * kMaxCode));
}

// Little-endian bytes of 'values', base64.
template <typename T>
std::string Base64Of(const std::vector<T>& values) {
  std::vector<unsigned char> bytes;
  bytes.reserve(values.size() * sizeof(T));
  for (const T value : values) {
    for (size_t b = 0; b < sizeof(T); ++b) {
      bytes.push_back(static_cast<unsigned char>(
          (static_cast<uint64_t>(value) >> (8 * b)) & 0xff));
    }
  }
  return absl::Base64Escape(absl::string_view(
      reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

// A JSON string; "</" is escaped too, so the JSON can sit in a <script>.
std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '/':
        out += "\\/";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          absl::StrAppendFormat(&out, "\\u%04x", c);
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// The points to show: all of them when few enough, else one per voxel of
// the smallest size (growing from the grid's spacing) that leaves at most
// 'max_points'. Every part of the site keeps points, evenly.
std::vector<size_t> ThinPoints(const SiteSeries& site, int max_points) {
  std::vector<size_t> kept(site.points.size());
  for (size_t i = 0; i < kept.size(); ++i) kept[i] = i;
  for (double voxel = kFirstVoxel; static_cast<int>(kept.size()) > max_points;
       voxel *= kVoxelGrowth) {
    struct Hash {
      size_t operator()(const std::tuple<int64_t, int64_t, int64_t>& k) const {
        return std::get<0>(k) * 73856093 ^ std::get<1>(k) * 19349663 ^
               std::get<2>(k) * 83492791;
      }
    };
    std::unordered_map<std::tuple<int64_t, int64_t, int64_t>, size_t, Hash>
        first;
    std::vector<size_t> thinned;
    for (size_t i = 0; i < site.points.size(); ++i) {
      const Eigen::Vector3d& p = site.points[i].position;
      const auto key =
          std::make_tuple(static_cast<int64_t>(std::floor(p.x() / voxel)),
                          static_cast<int64_t>(std::floor(p.y() / voxel)),
                          static_cast<int64_t>(std::floor(p.z() / voxel)));
      if (first.emplace(key, i).second) thinned.push_back(i);
    }
    kept = std::move(thinned);
  }
  return kept;
}

std::vector<Quantity> Quantities(const SiteAnalysis& analysis,
                                 const std::vector<size_t>& kept) {
  std::vector<Quantity> quantities = {
      {"temperature", "latest temperature", "°C", {}, {}},
      {"maturity", "maturity (Nurse–Saul)", "°C·h", {}, {}},
      {"strength", "estimated strength", "MPa", {}, {}}};
  for (const size_t i : kept) {
    const PointAnalysis& p = analysis.points[i];
    quantities[0].values.push_back(p.latest_temperature.value_or(kNaN));
    quantities[1].values.push_back(
        p.latest_maturity.has_value()
            ? p.latest_maturity->temperature_time_factor
            : kNaN);
    quantities[2].values.push_back(p.latest_strength.value_or(kNaN));
  }
  const double min_span[] = {1., 10., 1.};
  for (size_t q = 0; q < quantities.size(); ++q) {
    quantities[q].scale = ScaleOf(quantities[q].values, min_span[q]);
  }
  return quantities;
}

// The data the page reads: positions over the bounding box, every
// quantity's codes and colour scale, each point's wall (index into 'walls')
// and id.
std::string DataJson(const SiteSeries& site, const std::vector<size_t>& kept,
                     const std::vector<Quantity>& quantities) {
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Ones();
  for (size_t k = 0; k < kept.size(); ++k) {
    const Eigen::Vector3d& p = site.points[kept[k]].position;
    min = k == 0 ? p : min.cwiseMin(p);
    max = k == 0 ? p : max.cwiseMax(p);
  }
  std::vector<uint16_t> positions;
  std::vector<uint16_t> walls;
  std::vector<uint32_t> ids;
  std::unordered_map<int64_t, uint16_t> wall_index;
  for (size_t w = 0; w < site.walls.size(); ++w) {
    wall_index[site.walls[w].id] = static_cast<uint16_t>(w);
  }
  for (const size_t i : kept) {
    const MeasurementPoint& point = site.points[i];
    for (int a = 0; a < 3; ++a) {
      positions.push_back(Quantize(point.position[a], min[a], max[a]));
    }
    walls.push_back(wall_index[point.wall_id]);
    ids.push_back(static_cast<uint32_t>(point.id));
  }
  std::string json = absl::StrFormat(
      "{\"count\":%d,\"min\":[%.4f,%.4f,%.4f],\"max\":[%.4f,%.4f,%.4f],"
      "\"maxCode\":%d,\"noValue\":%d,\"positions\":\"%s\",\"walls\":\"%s\","
      "\"ids\":\"%s\",\"wallNames\":[",
      kept.size(), min.x(), min.y(), min.z(), max.x(), max.y(), max.z(),
      kMaxCode, kNoValue, Base64Of(positions), Base64Of(walls), Base64Of(ids));
  for (size_t w = 0; w < site.walls.size(); ++w) {
    absl::StrAppend(&json, w == 0 ? "" : ",", JsonString(site.walls[w].name));
  }
  absl::StrAppend(&json, "],\"quantities\":[");
  for (size_t q = 0; q < quantities.size(); ++q) {
    const Quantity& quantity = quantities[q];
    std::vector<uint16_t> codes;
    for (const double v : quantity.values) {
      codes.push_back(Quantize(v, quantity.scale.min, quantity.scale.max));
    }
    std::string stops;
    for (int s = 0; s < kColourStops; ++s) {
      const auto rgb = quantity.scale.Rgb(
          quantity.scale.min +
          (quantity.scale.max - quantity.scale.min) * s / (kColourStops - 1));
      absl::StrAppendFormat(&stops, "%s\"#%02x%02x%02x\"", s == 0 ? "" : ",",
                            rgb[0], rgb[1], rgb[2]);
    }
    absl::StrAppendFormat(
        &json,
        "%s{\"key\":\"%s\",\"label\":%s,\"unit\":%s,\"min\":%.6g,\"max\":%.6g,"
        "\"codes\":\"%s\",\"stops\":[%s]}",
        q == 0 ? "" : ",", quantity.key, JsonString(quantity.label),
        JsonString(quantity.unit), quantity.scale.min, quantity.scale.max,
        Base64Of(codes), stops);
  }
  absl::StrAppend(&json, "]}");
  return json;
}

// The viewer: three.js from the inlined module text (a blob: URL, so no
// network and no file next to the report), points with per-vertex colours,
// turntable camera, hover values, and the check the tests read.
constexpr char kViewerScript[] = R"js(
<script type="module">
const body = document.body;
const report = (state, pixels) => {
  body.setAttribute('data-webgl', state);
  body.setAttribute('data-webgl-pixels', pixels);
};
if (location.hash === '#view3d-only') body.classList.add('only-3d');
try {
  const data = JSON.parse(document.getElementById('view3d-data').textContent);
  const source = document.getElementById('three-module').textContent;
  const THREE = await import(URL.createObjectURL(
      new Blob([source], {type: 'text/javascript'})));
  const words = (b64, Type) => {
    const bin = atob(b64), bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return new Type(bytes.buffer);
  };
  const n = data.count, q = words(data.positions, Uint16Array);
  const walls = words(data.walls, Uint16Array), ids = words(data.ids, Uint32Array);
  const centre = [0, 1, 2].map(a => 0.5 * (data.min[a] + data.max[a]));
  const positions = new Float32Array(3 * n);
  for (let i = 0; i < 3 * n; i++) {
    const a = i % 3;
    positions[i] = data.min[a] + q[i] / data.maxCode * (data.max[a] - data.min[a])
        - centre[a];
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  const colours = new Float32Array(3 * n);
  geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
  const quantities = data.quantities.map(d => ({...d,
      codes: words(d.codes, Uint16Array),
      stops: d.stops.map(s => new THREE.Color(s))}));
  const value = (qu, i) => qu.codes[i] === data.noValue ? NaN :
      qu.min + qu.codes[i] / data.maxCode * (qu.max - qu.min);
  const canvas = document.getElementById('view3d-canvas');
  const renderer = new THREE.WebGLRenderer(
      {canvas, antialias: true, preserveDrawingBuffer: true});
  const background = 0x1f2328;
  renderer.setClearColor(background);
  const scene = new THREE.Scene();
  const material = new THREE.PointsMaterial(
      {size: 0.12, vertexColors: true, sizeAttenuation: true});
  scene.add(new THREE.Points(geometry, material));
  const extent = Math.max(1, ...[0, 1, 2].map(a => data.max[a] - data.min[a]));
  const camera = new THREE.PerspectiveCamera(45, 1, extent / 500, extent * 20);
  camera.up.set(0, 0, 1);
  const view = {azimuth: -2.2, elevation: 0.75, distance: 1.5 * extent};
  const place = () => {
    const c = Math.cos(view.elevation);
    camera.position.set(view.distance * c * Math.cos(view.azimuth),
        view.distance * c * Math.sin(view.azimuth),
        view.distance * Math.sin(view.elevation));
    camera.lookAt(0, 0, 0);
  };
  const draw = () => { place(); renderer.render(scene, camera); };
  const resize = () => {
    const width = canvas.parentElement.clientWidth;
    const height = Math.round(Math.min(0.75 * width, 0.7 * innerHeight));
    renderer.setPixelRatio(devicePixelRatio || 1);
    renderer.setSize(width, height, false);
    canvas.style.width = width + 'px';
    canvas.style.height = height + 'px';
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    draw();
  };
  const select = document.getElementById('view3d-quantity');
  const legend = document.getElementById('view3d-legend');
  const paint = () => {
    const qu = quantities[select.selectedIndex];
    for (let i = 0; i < n; i++) {
      const v = value(qu, i);
      let c;
      if (Number.isNaN(v)) {
        c = new THREE.Color(0.6, 0.6, 0.6);
      } else {
        const s = (qu.stops.length - 1) * (v - qu.min) / (qu.max - qu.min || 1);
        const k = Math.min(qu.stops.length - 2, Math.max(0, Math.floor(s)));
        c = qu.stops[k].clone().lerp(qu.stops[k + 1], Math.min(1, s - k));
      }
      colours[3 * i] = c.r; colours[3 * i + 1] = c.g; colours[3 * i + 2] = c.b;
    }
    geometry.attributes.color.needsUpdate = true;
    legend.querySelector('.bar').style.background = 'linear-gradient(to right,'
        + qu.stops.map(c => '#' + c.getHexString()).join(',') + ')';
    legend.querySelector('.lo').textContent = qu.min.toPrecision(3) + ' ' + qu.unit;
    legend.querySelector('.hi').textContent = qu.max.toPrecision(3) + ' ' + qu.unit;
    draw();
  };
  select.addEventListener('change', paint);
  // Turn with one pointer, zoom with the wheel or two.
  const pointers = new Map();
  let pinch = 0;
  canvas.addEventListener('pointerdown', e => {
    pointers.set(e.pointerId, [e.clientX, e.clientY]);
    canvas.setPointerCapture(e.pointerId);
  });
  const release = e => { pointers.delete(e.pointerId); pinch = 0; };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  const tip = document.getElementById('view3d-tip');
  const raycaster = new THREE.Raycaster();
  raycaster.params.Points.threshold = 0.1;
  const hover = e => {
    const r = canvas.getBoundingClientRect();
    raycaster.setFromCamera(new THREE.Vector2(
        2 * (e.clientX - r.left) / r.width - 1,
        1 - 2 * (e.clientY - r.top) / r.height), camera);
    const hit = raycaster.intersectObjects(scene.children)[0];
    if (!hit) { tip.hidden = true; return; }
    const i = hit.index;
    tip.hidden = false;
    tip.textContent = 'point ' + ids[i] + ', ' + data.wallNames[walls[i]] + ': '
        + quantities.map(qu => {
            const v = value(qu, i);
            return Number.isNaN(v) ? '–' : v.toFixed(qu.key === 'maturity' ? 0 : 1)
                + ' ' + qu.unit; }).join(', ');
    tip.style.left = (e.clientX - r.left + 12) + 'px';
    tip.style.top = (e.clientY - r.top + 12) + 'px';
  };
  canvas.addEventListener('pointermove', e => {
    if (!pointers.has(e.pointerId)) { hover(e); return; }
    const [x, y] = pointers.get(e.pointerId);
    pointers.set(e.pointerId, [e.clientX, e.clientY]);
    if (pointers.size === 1) {
      view.azimuth -= 0.01 * (e.clientX - x);
      view.elevation = Math.max(-1.5, Math.min(1.5,
          view.elevation + 0.01 * (e.clientY - y)));
    } else if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      const d = Math.hypot(a[0] - b[0], a[1] - b[1]);
      if (pinch > 0) view.distance *= pinch / d;
      pinch = d;
    }
    draw();
  });
  canvas.addEventListener('wheel', e => {
    e.preventDefault();
    view.distance *= Math.exp(0.001 * e.deltaY);
    draw();
  }, {passive: false});
  addEventListener('resize', resize);
  resize();
  paint();
  // The check: pixels of the first frame that are not the background.
  const gl = renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const pixels = new Uint8Array(4 * w * h);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  const bg = new THREE.Color(background);
  const [br, bgg, bb] = [bg.r, bg.g, bg.b].map(x => Math.round(255 * x));
  let drawn = 0;
  for (let i = 0; i < pixels.length; i += 4) {
    if (Math.abs(pixels[i] - br) + Math.abs(pixels[i + 1] - bgg)
        + Math.abs(pixels[i + 2] - bb) > 24) drawn++;
  }
  // And the values under the pointer, pointed at the first point.
  const r = canvas.getBoundingClientRect();
  const p = new THREE.Vector3(positions[0], positions[1], positions[2])
      .project(camera);
  hover({clientX: r.left + 0.5 * (p.x + 1) * r.width,
         clientY: r.top + 0.5 * (1 - p.y) * r.height});
  body.setAttribute('data-webgl-hover', tip.hidden ? '' : tip.textContent);
  tip.hidden = true;
  report(drawn > 0 ? 'ok' : 'blank', drawn);
} catch (error) {
  const unavailable = /WebGL/i.test(String(error));
  report(unavailable ? 'unavailable' : 'error: ' + error, 0);
  const note = document.getElementById('view3d-note');
  if (note) note.textContent = unavailable
      ? 'This browser cannot show the 3D view (no WebGL).'
      : 'The 3D view failed: ' + error;
}
</script>
)js";

}  // namespace

std::string ThreeModulePath() {
  const char* dir = std::getenv("THERMAL_SLAM_WEB_DIR");
  if (dir != nullptr && *dir != '\0') {
    return absl::StrCat(dir, "/three.module.min.js");
  }
  return absl::StrCat(THERMAL_SLAM_SOURCE_DIR,
                      "/thermal_slam/curing/web/node_modules/three/build/"
                      "three.module.min.js");
}

std::optional<std::string> ReadThreeModule() {
  std::ifstream in(ThreeModulePath(), std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().empty()) return std::nullopt;
  return text.str();
}

std::string View3dSection(const SiteSeries& site, const SiteAnalysis& analysis,
                          const proto::CuringOptions& options,
                          const std::optional<std::string>& three_module) {
  std::string html = "<section id=\"view3d\"><h2>3D view</h2>\n";
  if (!three_module.has_value()) {
    absl::StrAppend(&html, "<p class=\"note\">The 3D view needs three.js (",
                    HtmlEscape(ThreeModulePath()),
                    " is missing): run scripts/install_dependencies.sh, then "
                    "write the report again.</p></section>\n");
    return html;
  }
  const std::vector<size_t> kept =
      ThinPoints(site, options.report().view3d_max_points());
  const std::vector<Quantity> quantities = Quantities(analysis, kept);
  std::string options_html;
  for (const Quantity& q : quantities) {
    absl::StrAppend(&options_html, "<option>", HtmlEscape(q.label), " (",
                    q.unit, ")</option>");
  }
  absl::StrAppendFormat(
      &html,
      "<div class=\"view3d-controls\"><label>colour by <select "
      "id=\"view3d-quantity\">%s</select></label></div>\n"
      "<div class=\"view3d-box\"><canvas id=\"view3d-canvas\"></canvas>"
      "<div id=\"view3d-tip\" hidden></div></div>\n"
      "<div id=\"view3d-legend\" class=\"legend\"><div class=\"bar\"></div>"
      "<div class=\"view3d-range\"><span class=\"lo\"></span><span "
      "class=\"hi\"></span></div></div>\n"
      "<p class=\"note\" id=\"view3d-note\">%d of the %d measurement points "
      "(site frame, z up); grey: no value. Drag to turn, wheel or pinch to "
      "zoom, point at one for its values.</p>\n",
      options_html, kept.size(), site.points.size());
  // JSON and JavaScript inside <script>: "</script" must not appear (JSON
  // escapes '/'; in three.js's code only a string could hold it, where "<\/"
  // means the same).
  absl::StrAppend(
      &html, "<script type=\"application/json\" id=\"view3d-data\">",
      DataJson(site, kept, quantities),
      "</script>\n<script type=\"text/plain\" id=\"three-module\">",
      absl::StrReplaceAll(*three_module, {{"</script", "<\\/script"}}),
      "</script>\n", kViewerScript, "</section>\n");
  return html;
}

}  // namespace curing
}  // namespace thermal_slam
