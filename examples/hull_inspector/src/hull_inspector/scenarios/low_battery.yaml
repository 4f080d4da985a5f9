description: The same hull with a battery that lasts for one transect at most.
hull_length: 60
anomalies:
  - {at: 12, kind: corrosion patch, size_cm: 4}
  - {at: 41, kind: dent, size_cm: 15}
battery: 40
