# expect: 5:16: 'plugin_paths' entries are folder names, found a map
# expect: 10:32: a swap's 'type' expects LIBRARY.TYPE (e.g. basic.gain), found a list
# expect: 11:35: a swap's 'library' expects a file name, found a map
tick: 1ms
plugin_paths: [{dir: plugins}]
blocks:
  u: {type: basic.step}
  g: {type: basic.gain, inputs: {u: u.y}}
swaps:
  - {at: 10ms, block: g, type: [basic.gain], params: {k: 2}}
  - {at: 20ms, block: g, library: {file: pneuma_basic.so}}
