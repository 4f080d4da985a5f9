description: A 60 m hull with two anomalies and a full battery.
hull_length: 60
anomalies:
  - {at: 12, kind: corrosion patch, size_cm: 4}
  - {at: 41, kind: dent, size_cm: 15}
battery: 100
