#include "render/airframe_render.hpp"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <mutex>
#include <stdexcept>

#include "core/hover_problem.hpp"
#include "core/rotation.hpp"
#include "core/wrench_map.hpp"
#include "io/errors.hpp"
#include "render/figure_canvas.hpp"

namespace momav::render {
using namespace momav::core;
namespace {

std::mutex g_gl_mutex;  // one OSMesa context at a time

constexpr double kBodyRadius = 0.20;
constexpr double kArmRadius = 0.035;
constexpr double kDiscThickness = 0.03;
constexpr double kArrowLength = 0.55;
constexpr double kBodyAxisLength = 0.62;

void color(const Rgb& c) { glColor3d(c.r, c.g, c.b); }

// Rotates +z onto direction d (unit) for GLU quadrics.
void align_z(const Eigen::Vector3d& d) {
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  GLdouble m[16] = {R(0, 0), R(1, 0), R(2, 0), 0, R(0, 1), R(1, 1), R(2, 1), 0,
                    R(0, 2), R(1, 2), R(2, 2), 0, 0,       0,       0,       1};
  glMultMatrixd(m);
}

void cylinder(GLUquadric* q, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r0, double r1, bool caps) {
  const Eigen::Vector3d d = b - a;
  const double len = d.norm();
  if (len < 1e-9) return;
  glPushMatrix();
  glTranslated(a.x(), a.y(), a.z());
  align_z(d / len);
  gluCylinder(q, r0, r1, len, 32, 1);
  if (caps) {
    glPushMatrix();
    glRotated(180, 1, 0, 0);
    gluDisk(q, 0, r0, 32, 1);
    glPopMatrix();
    if (r1 > 0) {
      glTranslated(0, 0, len);
      gluDisk(q, 0, r1, 32, 1);
    }
  }
  glPopMatrix();
}

void draw_scene(const SceneLayout& s) {
  GLUquadric* q = gluNewQuadric();
  gluQuadricNormals(q, GLU_SMOOTH);
  // Body.
  color({0.30, 0.30, 0.33});
  gluSphere(q, kBodyRadius, 48, 32);
  for (const ArmPose& a : s.arms) {
    // Arm tube from the centre to the motor.
    color({0.20, 0.20, 0.22});
    cylinder(q, Eigen::Vector3d::Zero(), a.position, kArmRadius, kArmRadius, false);
    // Motor hub.
    color({0.12, 0.12, 0.12});
    glPushMatrix();
    glTranslated(a.position.x(), a.position.y(), a.position.z());
    gluSphere(q, kArmRadius * 1.6, 24, 16);
    glPopMatrix();
    // Propeller disc, centred on the motor, normal = thrust direction.
    color(a.spin > 0 ? kSpinPositiveColor : a.spin < 0 ? kSpinNegativeColor : kSpinUnknownColor);
    const Eigen::Vector3d h = a.disc_normal * (kDiscThickness / 2);
    cylinder(q, a.position - h, a.position + h, s.disc_radius, s.disc_radius, true);
    // Thrust arrow.
    const double len = kArrowLength * std::clamp(a.thrust, 0.0, 1.0);
    if (len > 0.02) {
      const Eigen::Vector3d dir = a.reversed ? Eigen::Vector3d(-a.disc_normal) : a.disc_normal;
      const Eigen::Vector3d p0 = a.position + dir * (kDiscThickness / 2);
      const double head = std::min(0.14, len * 0.45);
      const Eigen::Vector3d p1 = p0 + dir * (len - head), p2 = p0 + dir * len;
      color({0.10, 0.10, 0.10});
      cylinder(q, p0, p1, 0.018, 0.018, false);
      cylinder(q, p1, p2, 0.05, 0.0, true);
    }
  }
  if (s.body_axes) {
    // Body axes from the centre, thicker than the arm tubes so they show along an arm.
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = s.body_to_world.col(k);
      const Eigen::Vector3d p1 = d * (kBodyAxisLength - 0.12), p2 = d * kBodyAxisLength;
      color(kBodyAxisColors[k]);
      cylinder(q, Eigen::Vector3d::Zero(), p1, 0.045, 0.045, false);
      cylinder(q, p1, p2, 0.085, 0.0, true);
    }
  }
  gluDeleteQuadric(q);
}

}  // namespace

void hover_arm_angles(const Airframe& af, double roll_rad, double pitch_rad, std::vector<double>& angles,
                      std::vector<double>& thrust) {
  const WrenchMap map(af, WrenchMap::Options{false});
  const HoverProblem problem(map);
  const DofVector w = problem.least_norm(problem.hover_wrench(up_in_body(roll_rad, pitch_rad), 1.0));
  angles.clear();
  thrust.clear();
  for (int i = 0; i < af.arm_count(); ++i) {
    const int o = map.offset(i);
    if (af.arms[i].kind == ArmKind::Rotating) {
      angles.push_back(std::atan2(w(o + 1), w(o)));
      thrust.push_back(std::hypot(w(o), w(o + 1)));
    } else {
      thrust.push_back(w(o));  // signed along the fixed direction
    }
  }
}

SceneLayout layout_scene(const Airframe& af, const RenderOptions& opt) {
  SceneLayout s;
  const double roll = deg2rad(opt.orientation_deg.x()), pitch = deg2rad(opt.orientation_deg.y()),
               yaw = deg2rad(opt.orientation_deg.z());
  const Eigen::Matrix3d R = rotation_zyx(roll, pitch, yaw);
  s.body_to_world = R;
  s.body_axes = opt.body_axes;
  int rotating = 0;
  for (const Arm& a : af.arms) rotating += a.kind == ArmKind::Rotating;
  std::vector<double> angles, thrust;
  const bool given = !opt.arm_angles_rad.empty();
  if (given) {
    if (int(opt.arm_angles_rad.size()) != rotating)
      throw InputError(af.source_file, "RenderOptions.arm_angles_rad",
                       fmt::format("{} angles given, the airframe has {} rotating arms", opt.arm_angles_rad.size(), rotating));
    angles = opt.arm_angles_rad;
    thrust.assign(af.arm_count(), 1.0);
  } else {
    hover_arm_angles(af, roll, pitch, angles, thrust);
  }
  double rmax = 0;
  for (const Arm& a : af.arms) rmax = std::max(rmax, a.position_m.norm());
  s.scale_m = rmax > 0 ? rmax : 1.0;
  double tmax = 0;
  for (double t : thrust) tmax = std::max(tmax, std::abs(t));
  int k = 0;
  for (int i = 0; i < af.arm_count(); ++i) {
    const Arm& a = af.arms[i];
    ArmPose p;
    p.position = R * (a.position_m / s.scale_m);
    p.spin = a.spin;
    p.rotating = a.kind == ArmKind::Rotating;
    Eigen::Vector3d n;
    if (p.rotating) {
      p.arm_angle = angles[k++];
      n = a.thrust_at_angle(p.arm_angle);
    } else {
      n = a.thrust_direction;
      p.reversed = thrust[i] < 0;
    }
    p.disc_normal = (R * n).normalized();
    p.thrust = given ? 1.0 : (tmax > 0 ? std::abs(thrust[i]) / tmax : 0.0);
    s.arms.push_back(p);
  }
  // Discs as large as possible without two neighbours touching.
  double dmin = 2.0;
  for (std::size_t i = 0; i < s.arms.size(); ++i)
    for (std::size_t j = i + 1; j < s.arms.size(); ++j)
      dmin = std::min(dmin, (s.arms[i].position - s.arms[j].position).norm());
  s.disc_radius = std::clamp(0.46 * dmin, 0.12, 0.45);
  return s;
}

RgbaImage render_airframe(const Airframe& af, const RenderOptions& opt) {
  if (opt.width < 8 || opt.height < 8 || opt.width > 8192 || opt.height > 8192)
    throw InputError("", "RenderOptions.width/height", fmt::format("{}x{}: each side must be 8..8192 pixels", opt.width, opt.height));
  const int ss = std::clamp(opt.supersample, 1, 4);
  const int W = opt.width * ss, H = opt.height * ss;
  if (W > 8192 || H > 8192) return render_airframe(af, [&] { RenderOptions o = opt; o.supersample = ss - 1; return o; }());
  const SceneLayout scene = layout_scene(af, opt);

  std::lock_guard<std::mutex> lock(g_gl_mutex);
  std::vector<unsigned char> buf(std::size_t(W) * H * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa: cannot create a context");
  if (!OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, W, H)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("OSMesa: cannot bind the frame buffer");
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 at the top

  glViewport(0, 0, W, H);
  if (opt.transparent)
    glClearColor(1, 1, 1, 0);
  else
    glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);

  // Orthographic camera fitted to the scene.
  double extent = kBodyRadius;
  for (const ArmPose& a : scene.arms) extent = std::max(extent, a.position.norm() + scene.disc_radius + kArrowLength * a.thrust * 0.6);
  extent *= 1.06;
  const double aspect = double(opt.width) / opt.height;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double ex = aspect >= 1 ? extent * aspect : extent, ey = aspect >= 1 ? extent : extent / aspect;
  glOrtho(-ex, ex, -ey, ey, -10, 10);

  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  // Lights in eye coordinates: key light upper left, dim fill from the right.
  glEnable(GL_LIGHTING);
  const GLfloat ambient[] = {0.28f, 0.28f, 0.28f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat key_pos[] = {-0.45f, 0.65f, 1.0f, 0}, key_diff[] = {0.75f, 0.75f, 0.75f, 1}, spec[] = {0.35f, 0.35f, 0.35f, 1};
  const GLfloat fill_pos[] = {0.8f, -0.2f, 0.6f, 0}, fill_diff[] = {0.25f, 0.25f, 0.27f, 1};
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, key_pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key_diff);
  glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
  glEnable(GL_LIGHT1);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_pos);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_diff);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat mat_spec[] = {0.3f, 0.3f, 0.3f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);

  // View: camera on the direction (azimuth, elevation), world z up on screen.
  const double az = deg2rad(opt.azimuth_deg), el = deg2rad(opt.elevation_deg);
  const Eigen::Vector3d e(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(e);
  if (right.norm() < 1e-9) right = Eigen::Vector3d::UnitY().cross(e);
  right.normalize();
  const Eigen::Vector3d up = e.cross(right);
  const GLdouble view[16] = {right.x(), up.x(), e.x(), 0, right.y(), up.y(), e.y(), 0,
                             right.z(), up.z(), e.z(), 0, 0,         0,      0,     1};
  glMultMatrixd(view);
  draw_scene(scene);
  glFinish();

  // Average ss x ss blocks (anti-aliasing).
  RgbaImage img(opt.width, opt.height);
  const int n = ss * ss;
  for (int y = 0; y < opt.height; ++y)
    for (int x = 0; x < opt.width; ++x) {
      unsigned sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < ss; ++dy)
        for (int dx = 0; dx < ss; ++dx) {
          const unsigned char* p = &buf[(std::size_t(y * ss + dy) * W + (x * ss + dx)) * 4];
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      std::uint8_t* q = img.at(x, y);
      for (int c = 0; c < 4; ++c) q[c] = std::uint8_t((sum[c] + n / 2) / n);
    }
  OSMesaDestroyContext(ctx);
  return img;
}

KeyBox draw_render_key(RgbaImage& img, const Airframe& af, bool body_axes) {
  bool pos = false, neg = false, none = false;
  for (const Arm& a : af.arms) (a.spin > 0 ? pos : a.spin < 0 ? neg : none) = true;
  struct Entry {
    Rgb color;
    std::string text;
    bool disc;
  };
  std::vector<Entry> entries;
  if (pos) entries.push_back({kSpinPositiveColor, "propeller spin s = +1", true});
  if (neg) entries.push_back({kSpinNegativeColor, "propeller spin s = \u22121", true});
  if (none) entries.push_back({kSpinUnknownColor, "spin not given", true});
  entries.push_back({{0.10, 0.10, 0.10}, "thrust (hover allocation)", false});
  if (body_axes) {
    const char* names[3] = {"body x", "body y", "body z"};
    for (int k = 0; k < 3; ++k) entries.push_back({kBodyAxisColors[k], names[k], false});
  }
  cairo_surface_t* surf = surface_from_image(img);
  cairo_t* cr = cairo_create(surf);
  const double font = std::clamp(img.height / 45.0, 8.0, 14.0), lh = font * 1.45;
  set_font(cr, font);
  double tw = 0;
  for (const auto& e : entries) tw = std::max(tw, text_width(cr, e.text));
  KeyBox box;
  box.w = int(std::ceil(tw + font * 3.2));
  box.h = int(std::ceil(entries.size() * lh + font * 0.6));
  box.x = int(font * 0.6);
  box.y = img.height - box.h - int(font * 0.6);
  cairo_rectangle(cr, box.x + 0.5, box.y + 0.5, box.w, box.h);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const double cy = box.y + font * 0.3 + (k + 0.5) * lh, x0 = box.x + font * 0.5;
    set_color(cr, entries[k].color);
    if (entries[k].disc) {
      cairo_arc(cr, x0 + font * 0.8, cy, font * 0.5, 0, 2 * M_PI);
      cairo_fill(cr);
    } else {
      cairo_set_line_width(cr, std::max(2.0, font * 0.22));
      cairo_move_to(cr, x0, cy);
      cairo_line_to(cr, x0 + font * 1.2, cy);
      cairo_stroke(cr);
      cairo_move_to(cr, x0 + font * 1.7, cy);
      cairo_line_to(cr, x0 + font * 1.1, cy - font * 0.35);
      cairo_line_to(cr, x0 + font * 1.1, cy + font * 0.35);
      cairo_close_path(cr);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    draw_text(cr, entries[k].text, x0 + font * 2.2, cy);
  }
  cairo_destroy(cr);
  img = image_from_surface(surf);
  cairo_surface_destroy(surf);
  return box;
}

}  // namespace momav::render
