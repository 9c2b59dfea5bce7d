#include <gouge/experiment/frame.hpp>

namespace gouge::experiment {

void Frame::clear() {
  for (auto* v : {&vertices, &velocity, &force, &from, &to, &point, &normal}) v->clear();
  for (auto* v : {&omega, &angle, &theta, &torque, &fn, &ft, &delta, &xi}) v->clear();
  for (auto* v : {&id, &pi, &pj}) v->clear();
  offsets.clear();
  kind.clear();
  sliding.clear();
}

void Frame::write(const std::filesystem::path& stem, io::VtkEncoding encoding) const {
  io::ParticleFrame p;
  p.vertices = vertices;
  p.offsets = offsets;
  p.velocity = velocity;
  p.angular_velocity = omega;
  p.rotation = angle;
  p.accumulated_rotation = theta;
  p.force = force;
  p.torque = torque;
  p.kind = kind;
  p.id = id;
  io::ContactFrame c;
  c.from = from;
  c.to = to;
  c.point = point;
  c.normal = normal;
  c.normal_force = fn;
  c.tangential_force = ft;
  c.deformation = delta;
  c.tangential_spring = xi;
  c.sliding = sliding;
  c.particle_i = pi;
  c.particle_j = pj;
  io::write_particles(std::filesystem::path(stem).concat("_particles.vtp"), p, encoding);
  io::write_contacts(std::filesystem::path(stem).concat("_contacts.vtp"), c, encoding);
}

}  // namespace gouge::experiment
