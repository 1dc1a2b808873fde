format: csv
delimiter: ";"
columns:
  time: {column: t, unit: s}
  lat: {column: la, unit: deg}
  lon: {column: lo, unit: deg}
  heading: {column: h, unit: deg}
  rudder: {column: r, unit: deg, positive: port}
