<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>org.teddyx</groupId>
  <artifactId>teddyx-parent</artifactId>
  <version>0.1.0</version>
  <packaging>pom</packaging>
  <name>TeddyX</name>
  <description>Sketch a closed stroke, get a smooth 3D figure, feel and sculpt it with a haptic device.</description>

  <modules>
    <module>falcon-jni</module>
    <module>teddyx-app</module>
    <module>src/test</module>
  </modules>

  <properties>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <project.reporting.outputEncoding>UTF-8</project.reporting.outputEncoding>
    <maven.compiler.release>17</maven.compiler.release>

    <!-- Every version is pinned here, once. -->
    <jogl.version>2.6.0</jogl.version>
    <ode4j.version>0.5.3</ode4j.version>
    <jts.version>1.20.0</jts.version>
    <ejml.version>0.46.1</ejml.version>
    <junit.version>5.14.5</junit.version>
    <jmh.version>1.37</jmh.version>

    <compiler.plugin.version>3.13.0</compiler.plugin.version>
    <surefire.plugin.version>3.5.4</surefire.plugin.version>
    <jar.plugin.version>3.4.2</jar.plugin.version>
    <resources.plugin.version>3.3.1</resources.plugin.version>
    <install.plugin.version>3.1.3</install.plugin.version>
    <clean.plugin.version>3.4.0</clean.plugin.version>
    <dependency.plugin.version>3.8.1</dependency.plugin.version>
    <exec.plugin.version>3.5.0</exec.plugin.version>

    <!-- Tests that need an X display skip without one unless this is true (the test command sets it). -->
    <teddyx.requireDisplay>false</teddyx.requireDisplay>
    <!-- The shared corpus folder tests read (they skip without it); -Dteddyx.shared=DIR points elsewhere. -->
    <teddyx.shared>${maven.multiModuleProjectDirectory}/../shared</teddyx.shared>
    <skipTests>false</skipTests>
  </properties>

  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.teddyx</groupId>
        <artifactId>falcon-jni</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.teddyx</groupId>
        <artifactId>teddyx-app</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.jogamp.gluegen</groupId>
        <artifactId>gluegen-rt-main</artifactId>
        <version>${jogl.version}</version>
        <exclusions>
          <exclusion>
            <groupId>antlr</groupId>
            <artifactId>antlr</artifactId>
          </exclusion>
        </exclusions>
      </dependency>
      <dependency>
        <groupId>org.jogamp.jogl</groupId>
        <artifactId>jogl-all-main</artifactId>
        <version>${jogl.version}</version>
      </dependency>
      <dependency>
        <groupId>org.ode4j</groupId>
        <artifactId>core</artifactId>
        <version>${ode4j.version}</version>
      </dependency>
      <dependency>
        <groupId>org.ejml</groupId>
        <artifactId>ejml-ddense</artifactId>
        <version>${ejml.version}</version>
      </dependency>
      <dependency>
        <groupId>org.locationtech.jts</groupId>
        <artifactId>jts-core</artifactId>
        <version>${jts.version}</version>
      </dependency>
      <dependency>
        <groupId>org.junit.jupiter</groupId>
        <artifactId>junit-jupiter</artifactId>
        <version>${junit.version}</version>
      </dependency>
      <dependency>
        <groupId>org.openjdk.jmh</groupId>
        <artifactId>jmh-core</artifactId>
        <version>${jmh.version}</version>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <build>
    <pluginManagement>
      <plugins>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-compiler-plugin</artifactId>
          <version>${compiler.plugin.version}</version>
          <configuration>
            <release>17</release>
            <compilerArgs>
              <arg>-Xlint:all</arg>
              <arg>-Werror</arg>
            </compilerArgs>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-surefire-plugin</artifactId>
          <version>${surefire.plugin.version}</version>
          <configuration>
            <systemPropertyVariables>
              <teddyx.requireDisplay>${teddyx.requireDisplay}</teddyx.requireDisplay>
              <teddyx.shared>${teddyx.shared}</teddyx.shared>
              <!-- Each build tests the native library it just made, never one cached by another build. -->
              <teddyx.falcon.cache>${project.build.directory}/native-cache</teddyx.falcon.cache>
            </systemPropertyVariables>
            <trimStackTrace>false</trimStackTrace>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-jar-plugin</artifactId>
          <version>${jar.plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-resources-plugin</artifactId>
          <version>${resources.plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-install-plugin</artifactId>
          <version>${install.plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-clean-plugin</artifactId>
          <version>${clean.plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-dependency-plugin</artifactId>
          <version>${dependency.plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.codehaus.mojo</groupId>
          <artifactId>exec-maven-plugin</artifactId>
          <version>${exec.plugin.version}</version>
        </plugin>
      </plugins>
    </pluginManagement>
  </build>
</project>
