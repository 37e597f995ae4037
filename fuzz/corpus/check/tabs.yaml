document:
	title: A
