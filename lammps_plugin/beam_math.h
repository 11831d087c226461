/* Small vector and quaternion helpers of the beam/plastic bond style (header only).
   Quaternions are (w, x, y, z) and rotate body-frame vectors into the lab frame, the
   convention of LAMMPS' atom->quat (atom style bpm/sphere, fix nve/bpm/sphere). */
#ifndef BEAM_PLASTIC_MATH_H
#define BEAM_PLASTIC_MATH_H

#include <cmath>

namespace BeamMath {

inline double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline void cross(const double *a, const double *b, double *c)
{
  const double c0 = a[1] * b[2] - a[2] * b[1];
  const double c1 = a[2] * b[0] - a[0] * b[2];
  const double c2 = a[0] * b[1] - a[1] * b[0];
  c[0] = c0;
  c[1] = c1;
  c[2] = c2;
}
inline double norm(const double *a) { return std::sqrt(dot(a, a)); }

// c = a b (Hamilton product)
inline void qmul(const double *a, const double *b, double *c)
{
  const double w = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  const double x = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  const double y = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  const double z = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
  c[0] = w;
  c[1] = x;
  c[2] = y;
  c[3] = z;
}
inline void qconj(const double *a, double *c)
{
  c[0] = a[0];
  c[1] = -a[1];
  c[2] = -a[2];
  c[3] = -a[3];
}
inline void qnormalize(double *q)
{
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int k = 0; k < 4; k++) q[k] /= n;
}

// out = R(q) v (body -> lab)
inline void qrot(const double *q, const double *v, double *out)
{
  // v + 2 w (u x v) + 2 u x (u x v), u = vector part
  double t[3], u[3] = {q[1], q[2], q[3]};
  cross(u, v, t);
  for (int k = 0; k < 3; k++) t[k] *= 2.0;
  double ut[3];
  cross(u, t, ut);
  for (int k = 0; k < 3; k++) out[k] = v[k] + q[0] * t[k] + ut[k];
}
// out = R(q)^T v (lab -> body)
inline void qrot_inv(const double *q, const double *v, double *out)
{
  double qc[4];
  qconj(q, qc);
  qrot(qc, v, out);
}

// rotation vector of a unit quaternion (|angle| <= pi)
inline void qlog(const double *q_in, double *phi)
{
  double q[4] = {q_in[0], q_in[1], q_in[2], q_in[3]};
  if (q[0] < 0.0)
    for (int k = 0; k < 4; k++) q[k] = -q[k];
  const double s = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  double f;
  if (s < 1e-7) {
    // 2 atan2(s, w) / s = (2 / w) (1 - s^2 / (3 w^2) + ...)
    const double r = s / q[0];
    f = 2.0 / q[0] * (1.0 - r * r / 3.0);
  } else {
    f = 2.0 * std::atan2(s, q[0]) / s;
  }
  phi[0] = f * q[1];
  phi[1] = f * q[2];
  phi[2] = f * q[3];
}

// unit quaternion of a rotation vector
inline void qexp(const double *phi, double *q)
{
  const double th = norm(phi);
  double c, sf;    // cos(th/2), sin(th/2)/th
  if (th < 1e-6) {
    c = 1.0 - th * th / 8.0;
    sf = 0.5 - th * th / 48.0;
  } else {
    c = std::cos(0.5 * th);
    sf = std::sin(0.5 * th) / th;
  }
  q[0] = c;
  q[1] = sf * phi[0];
  q[2] = sf * phi[1];
  q[3] = sf * phi[2];
  qnormalize(q);
}

// out = J_l(phi)^-T g: the gradient of E(phi) with respect to a lab-frame (left)
// rotation of the second body, expressed in the frame phi lives in.
//   J_l^-1 = I - [phi]/2 + beta [phi]^2,  beta = 1/th^2 - (1 + cos th) / (2 th sin th)
inline void jlinvT(const double *phi, const double *g, double *out)
{
  const double th2 = dot(phi, phi);
  double beta;
  if (th2 < 1e-6)
    beta = 1.0 / 12.0 + th2 / 720.0 + th2 * th2 / 30240.0;
  else {
    const double th = std::sqrt(th2);
    beta = 1.0 / th2 - (1.0 + std::cos(th)) / (2.0 * th * std::sin(th));
  }
  double pg[3], ppg[3];
  cross(phi, g, pg);
  cross(phi, pg, ppg);
  for (int k = 0; k < 3; k++) out[k] = g[k] + 0.5 * pg[k] + beta * ppg[k];
}

}    // namespace BeamMath

#endif
