name: color-only
# A robot with a colour camera and no depth sensor; its base is localized in the semantic map.
capabilities: [color, localization]
