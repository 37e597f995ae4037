document:
  title: café
