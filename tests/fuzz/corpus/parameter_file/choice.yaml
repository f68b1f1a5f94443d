control: nosuch
