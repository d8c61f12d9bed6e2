name: pr2
# A PR2-like robot: a Kinect in the head gives registered depth and colour; the base is localized
# in the semantic map.
capabilities: [depth, color, localization]
