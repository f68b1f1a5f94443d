model: nosuch
