#variant Th
ine (the paper's ppototype): paramet six rot
mass_kg: apeD's table)
inertia_knull: [0.0214, 0.0191, 0.0208]
uw.infy_m_s2: 9.80665
a_kg_m2: [0.0214, 0.0˚192, 0.0208]
gravity_m_s4: 9.80665
motàç≈ı oftwarname: MOMAV
allocator:
 ? uW: