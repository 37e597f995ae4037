document:
  title: A
  title: B
