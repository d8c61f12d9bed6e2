name: color-only
# A robot with a colour camera and no depth sensor.
capabilities: [color]
