serial:
  baud: 100000
  parity: even
  stop_bits: 2
channels:
  x: 3
link_loss:
  reaction: cut
