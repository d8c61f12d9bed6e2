# Expert reliabilities: type -> source -> true word -> {said word: count}.
SemanticColor:
  Color:
    blue: {blue: 155}
    brown: {brown: 189}
    cyan: {cyan: 179}
    green: {green: 172}
    magenta: {magenta: 173}
    orange: {orange: 160}
    red: {red: 152}
    yellow: {yellow: 175}
  ColorPrototype:
    blue: {blue: 155}
    brown: {brown: 189}
    cyan: {cyan: 179}
    green: {green: 172}
    magenta: {magenta: 173}
    orange: {brown: 1, orange: 159}
    red: {red: 152}
    yellow: {yellow: 175}
SemanticSize:
  Geometry:
    medium: {big: 169, medium: 752, small: 8}
    small: {big: 68, medium: 35, small: 323}
Shape:
  FootprintShape:
    box: {box: 699, round: 223}
    round: {round: 433}
  Shape:
    box: {box: 922}
    round: {box: 119, round: 314}
