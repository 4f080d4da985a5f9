# expect: :3: not UTF-8 text
vehicle:
  name: ÿþ
