name: MOMAV
allocator:
  uw: 1.0
  upw: 1.0e4
  upl: 0.05
  uph: 0.95
  aw: 5.0e-6
  apw: 5.0e-4
  aph_rad_s: 3.14
  du_max: 0.05
  da_max_rad: 0.05
  tol_G: 1.0e-3
  tol_O: 1.0e-3
  max_iter: 16
  max_fail: 4
