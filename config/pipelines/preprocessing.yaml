# The frame-level preprocessing every pipeline starts with.
name: preprocessing
annotators:
  - DepthToCloud
  - name: OrganizedNormals
    params: {window: 3}
