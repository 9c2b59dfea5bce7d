#include <gouge/experiment/frame.hpp>

#include <vector>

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
  // Elastic strains of each contact, δ/|l| and ξ/|l| with l = to − from, the branch vector between
  // the two centroids (ContactView::normal_strain(), tangential_strain()); derived here rather than
  // stored, so that the checkpointed frame keeps its layout.
  std::vector<double> normal_strain(delta.size()), tangential_strain(xi.size());
  for (std::size_t k = 0; k < delta.size(); ++k) {
    const double length = (to[k] - from[k]).norm();
    normal_strain[k] = length > 0 ? delta[k] / length : 0.0;
    tangential_strain[k] = length > 0 ? xi[k] / length : 0.0;
  }
  c.normal_strain = normal_strain;
  c.tangential_strain = tangential_strain;
  io::write_particles(std::filesystem::path(stem).concat("_particles.vtp"), p, encoding);
  io::write_contacts(std::filesystem::path(stem).concat("_contacts.vtp"), c, encoding);
}

}  // namespace gouge::experiment
