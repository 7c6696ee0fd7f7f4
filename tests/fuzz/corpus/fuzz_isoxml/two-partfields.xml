<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by hand after ISO11783_TaskFile_V4-3.xsd, laid out as farm management software
     does: two partfields of one farm near Plovdiv, the first clockwise with its closing point,
     the second counter-clockwise without, and with a headland polygon Furrow does not read. -->
<ISO11783_TaskData VersionMajor="4" VersionMinor="3" ManagementSoftwareManufacturer="AgroOffice"
                   ManagementSoftwareVersion="12.4.1" DataTransferOrigin="1" lang="en">
  <CTR A="CTR-1" B="Petrov Brothers" D="Plovdiv"/>
  <FRM A="FRM-7" B="Maritsa Farm" I="CTR-1"/>
  <PFD A="PFD-1" B="F-0012" C="Gärtnerweg" D="22034" E="CTR-1" F="FRM-7">
    <PLN A="1" B="Outline" C="22034" E="PLN-1">
      <LSG A="1">
        <PNT A="2" C="42.151000000" D="24.750000000"/>
        <PNT A="2" C="42.151000000" D="24.752400000"/>
        <PNT A="2" C="42.150000000" D="24.752400000"/>
        <PNT A="2" C="42.150000000" D="24.750000000"/>
        <PNT A="2" C="42.151000000" D="24.750000000"/>
      </LSG>
    </PLN>
  </PFD>
  <PFD A="PFD-2" C="Long Acre" D="37878" E="CTR-1" F="FRM-7">
    <PLN A="10" B="Headland" E="PLN-2">
      <LSG A="1">
        <PNT A="2" C="42.140" D="24.760"/>
        <PNT A="2" C="42.140" D="24.763"/>
        <PNT A="2" C="42.141" D="24.7635"/>
        <PNT A="2" C="42.1415" D="24.7615"/>
        <PNT A="2" C="42.141" D="24.760"/>
      </LSG>
    </PLN>
    <PLN A="1" B="Outline" E="PLN-3">
      <LSG A="1">
        <PNT A="2" C="42.140" D="24.760"/>
        <PNT A="2" C="42.140" D="24.763"/>
        <PNT A="2" C="42.141" D="24.7635"/>
        <PNT A="2" C="42.1415" D="24.7615"/>
        <PNT A="2" C="42.141" D="24.760"/>
      </LSG>
    </PLN>
    <PNT A="3" B="Gate" C="42.140" D="24.7615"/>
  </PFD>
</ISO11783_TaskData>
