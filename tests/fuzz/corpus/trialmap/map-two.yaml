format: nmea
antennas:
  - {talker: GP, x: 150 m}
  - {talker: GN, x: -150 m}
